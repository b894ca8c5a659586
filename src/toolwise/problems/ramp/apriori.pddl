; The ramp problem: the actions the robot is given a priori. The reward lies
; on a platform; pickup needs the robot on the same platform, and no action
; here gets it up there.
(define (domain ramp)
  (:requirements :strips :typing)
  (:types item platform ramp agent hand - object
          box - item)
  (:constants robot - agent gripper - hand)
  (:predicates
    (holding ?a - agent ?o - item)
    (empty ?h - hand)
    (on ?x - object ?y - object)
    (against ?r - ramp ?p - platform)
    (touching ?x - object ?y - object))
  (:action pickup
    :parameters (?obj - item ?p - platform)
    :precondition (and (empty gripper) (on ?obj ?p) (on robot ?p))
    :effect (and (holding robot ?obj) (not (empty gripper)) (not (on ?obj ?p))))
  (:action drop
    :parameters (?obj - item)
    :precondition (holding robot ?obj)
    :effect (and (empty gripper) (not (holding robot ?obj)))))
