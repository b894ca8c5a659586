; Test data: the ramp domain as `toolwise learn ramp --seed 0` wrote it (the a-priori
; actions and the learned ones), for the interoperability tests.
(define (domain ramp)
  (:requirements :strips :typing :numeric-fluents)
  (:types box - item agent hand item platform ramp)
  (:constants gripper - hand robot - agent)
  (:predicates
    (holding ?x0 - agent ?x1 - item)
    (empty ?x0 - hand)
    (on ?x0 ?x1)
    (against ?x0 - ramp ?x1 - platform)
    (touching ?x0 ?x1)
  )
  (:functions
    (height ?x0) - number
    (slope ?x0) - number
  )
  (:action pickup
    :parameters (?obj - item ?p - platform)
    :precondition (and (empty gripper) (on ?obj ?p) (on robot ?p))
    :effect (and (holding robot ?obj) (not (empty gripper)) (not (on ?obj ?p)))
  )
  (:action drop
    :parameters (?obj - item)
    :precondition (holding robot ?obj)
    :effect (and (empty gripper) (not (holding robot ?obj)))
  )
  (:action ramp_to_on_platform
    :parameters (?ramp - ramp ?platform - platform)
    :precondition (and (against ?ramp ?platform) (empty gripper) (> (height ?ramp) (- (height ?platform) 0.02)) (< (slope ?ramp) 0.46))
    :effect (on robot ?platform)
  )
  (:action ramp_to_against_platform
    :parameters (?ramp - ramp ?platform - platform)
    :precondition (empty gripper)
    :effect (against ?ramp ?platform)
  )
)
