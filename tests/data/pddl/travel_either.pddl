; A small zenotravel-like domain: people and aircraft are both located in cities.
(define (domain travel)
  (:requirements :strips :typing)
  (:types aircraft person city - object)
  (:predicates
    (located ?x - (either person aircraft) ?c - city)
    (in ?p - person ?a - aircraft))
  (:action board
    :parameters (?p - person ?a - aircraft ?c - city)
    :precondition (and (located ?p ?c) (located ?a ?c))
    :effect (and (in ?p ?a) (not (located ?p ?c))))
  (:action debark
    :parameters (?p - person ?a - aircraft ?c - city)
    :precondition (and (in ?p ?a) (located ?a ?c))
    :effect (and (located ?p ?c) (not (in ?p ?a))))
  (:action fly
    :parameters (?a - aircraft ?from ?to - city)
    :precondition (located ?a ?from)
    :effect (and (located ?a ?to) (not (located ?a ?from))))
  (:action wave
    :parameters (?x - (either person aircraft) ?c - city)
    :precondition (located ?x ?c)
    :effect (and)))
