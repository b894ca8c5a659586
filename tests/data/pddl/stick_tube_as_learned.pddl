; Test data: the stick-and-tube domain as `toolwise learn stick-tube --seed 0` wrote it
; (the a-priori actions and the learned one), for the interoperability tests.
(define (domain stick-tube)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions :existential-preconditions :numeric-fluents)
  (:types box stick - item agent hand item tube)
  (:constants gripper - hand robot - agent)
  (:predicates
    (holding ?x0 - agent ?x1 - item)
    (empty ?x0 - hand)
    (in ?x0 - item ?x1 - tube)
  )
  (:functions
    (length ?x0) - number
    (width ?x0) - number
  )
  (:action pickup
    :parameters (?obj - item)
    :precondition (and (empty gripper) (not (exists (?tube - tube) (in ?obj ?tube))))
    :effect (and (holding robot ?obj) (not (empty gripper)))
  )
  (:action drop
    :parameters (?obj - item)
    :precondition (holding robot ?obj)
    :effect (and (empty gripper) (not (holding robot ?obj)))
  )
  (:action stick_out_of_tube
    :parameters (?stick - stick ?box - box ?tube - tube)
    :precondition (and (holding robot ?stick) (in ?box ?tube) (< (width ?stick) (width ?tube)) (> (length ?stick) (+ (length ?tube) 0.1)))
    :effect (not (in ?box ?tube))
  )
)
