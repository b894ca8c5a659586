; The stick-and-tube problem: the actions the robot is given a priori
; (Brown & Sammut 2007, Figure 2). They do not suffice: a reward inside a
; tube cannot be picked up, and no action here takes it out.
(define (domain stick-tube)
  (:requirements :strips :typing :negative-preconditions :existential-preconditions
                 :numeric-fluents)
  (:types item tube agent hand - object
          stick box - item)
  (:constants robot - agent gripper - hand)
  (:predicates
    (holding ?a - agent ?o - item)
    (empty ?h - hand)
    (in ?o - item ?t - tube))
  (:functions
    (length ?x - object) - number
    (width ?x - object) - number)
  (:action pickup
    :parameters (?obj - item)
    :precondition (and (empty gripper)
                       (not (exists (?tube - tube) (in ?obj ?tube))))
    :effect (and (holding robot ?obj) (not (empty gripper))))
  (:action drop
    :parameters (?obj - item)
    :precondition (holding robot ?obj)
    :effect (and (empty gripper) (not (holding robot ?obj)))))
