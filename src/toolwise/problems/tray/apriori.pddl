; The tray problem: the actions the robot is given a priori. It can carry one
; object at a time between rooms, and put a held object down on a tray;
; nothing here moves five at once.
(define (domain tray)
  (:requirements :strips :typing)
  (:types item tray room agent hand wall - object
          box - item)
  (:constants robot - agent gripper - hand)
  (:predicates
    (holding ?a - agent ?o - item)
    (empty ?h - hand)
    (on ?x - object ?y - object)
    (at ?x - object ?r - room)
    (touching ?x - object ?y - object))
  (:action pickup
    :parameters (?obj - item)
    :precondition (empty gripper)
    :effect (and (holding robot ?obj) (not (empty gripper))))
  (:action drop
    :parameters (?obj - item)
    :precondition (holding robot ?obj)
    :effect (and (empty gripper) (not (holding robot ?obj))))
  (:action put_on
    :parameters (?obj - item ?tray - tray)
    :precondition (holding robot ?obj)
    :effect (and (on ?obj ?tray) (empty gripper) (not (holding robot ?obj))))
  (:action goto
    :parameters (?from ?to - room)
    :precondition (at robot ?from)
    :effect (and (at robot ?to) (not (at robot ?from)))))
