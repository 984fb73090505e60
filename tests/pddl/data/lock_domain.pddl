; One key, one door: opening the door uses the key up, so only one of two doors can be opened.
(define (domain lock)
  (:requirements :strips :typing :negative-preconditions)
  (:types door)
  (:predicates (have-key) (open ?d - door))
  (:action open :parameters (?d - door)
    :precondition (and (have-key) (not (open ?d)))
    :effect (and (open ?d) (not (have-key)))))
