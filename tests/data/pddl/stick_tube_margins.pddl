; Test data: the a-priori stick-and-tube actions plus push-from-tube with margins,
; as a robot learns it from a simulator: longer than the tube by 0.1, narrower by 0.02.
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
    :effect (and (empty gripper) (not (holding robot ?obj))))
  (:action push-from-tube
    :parameters (?obj - item ?stick - stick ?tube - tube)
    :precondition (and (holding robot ?stick) (in ?obj ?tube)
                       (> (length ?stick) (+ (length ?tube) 0.1))
                       (< (width ?stick) (- (width ?tube) 0.02)))
    :effect (not (in ?obj ?tube))))
