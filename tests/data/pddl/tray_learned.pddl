; Test data: the tray domain as `toolwise learn tray --seed 1` wrote it (the a-priori
; actions and the learned tray_to_at_room), for the interoperability tests.
(define (domain tray)
  (:requirements :strips :typing :negative-preconditions :equality :numeric-fluents)
  (:types agent hand item room symbol tray wall - object_ box - item object_)
  (:constants gripper - hand robot - agent up - symbol)
  (:predicates
    (holding ?x0 - agent ?x1 - item)
    (empty ?x0 - hand)
    (on ?x0 ?x1)
    (at ?x0 - object_ ?x1 - room)
    (touching ?x0 ?x1)
    (orientation ?x0 ?x1)
  )
  (:functions
    (length ?x0) - number
    (width ?x0) - number
    (rim ?x0) - number
  )
  (:action pickup
    :parameters (?obj - item)
    :precondition (empty gripper)
    :effect (and (holding robot ?obj) (not (empty gripper)))
  )
  (:action drop
    :parameters (?obj - item)
    :precondition (holding robot ?obj)
    :effect (and (empty gripper) (not (holding robot ?obj)))
  )
  (:action put_on
    :parameters (?obj - item ?tray - tray)
    :precondition (holding robot ?obj)
    :effect (and (on ?obj ?tray) (empty gripper) (not (holding robot ?obj)))
  )
  (:action goto
    :parameters (?from - room ?to - room)
    :precondition (at robot ?from)
    :effect (and (at robot ?to) (not (at robot ?from)))
  )
  (:action tray_to_at_room
    :parameters (?tray - tray ?box - box ?room - room ?box2 - box ?box3 - box ?box4 - box ?box5 - box)
    :precondition (and (empty gripper) (on ?box ?tray) (on ?box2 ?tray) (on ?box3 ?tray) (on ?box4 ?tray) (on ?box5 ?tray) (not (= ?box ?box2)) (not (= ?box ?box3)) (not (= ?box ?box4)) (not (= ?box ?box5)) (not (= ?box2 ?box3)) (not (= ?box2 ?box4)) (not (= ?box2 ?box5)) (not (= ?box3 ?box4)) (not (= ?box3 ?box5)) (not (= ?box4 ?box5)) (orientation ?tray up) (> (length ?tray) 0.43) (> (width ?tray) 0.2) (> (rim ?tray) 0.01))
    :effect (and (at ?box ?room) (at ?box2 ?room) (at ?box3 ?room) (at ?box4 ?room) (at ?box5 ?room))
  )
)
