; The hook problem: the actions the robot is given a priori. As in the stick
; and tube, a reward in a tube cannot be picked up, and nothing here takes it
; out; this tube is closed at its far end, so it can only come out the way a
; tool goes in.
(define (domain hook-tube)
  (:requirements :strips :typing :negative-preconditions :existential-preconditions
                 :numeric-fluents)
  (:types item tube agent hand - object
          stick hook box - item)
  (:constants robot - agent gripper - hand)
  (:predicates
    (holding ?a - agent ?o - item)
    (empty ?h - hand)
    (in ?o - item ?t - tube))
  (:functions
    (length ?x - object) - number
    (width ?x - object) - number
    (tip ?x - object) - number)
  (:action pickup
    :parameters (?obj - item)
    :precondition (and (empty gripper)
                       (not (exists (?tube - tube) (in ?obj ?tube))))
    :effect (and (holding robot ?obj) (not (empty gripper))))
  (:action drop
    :parameters (?obj - item)
    :precondition (holding robot ?obj)
    :effect (and (empty gripper) (not (holding robot ?obj)))))
