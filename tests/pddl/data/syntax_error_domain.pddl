(define (domain broken)
  (:predicates (p ?x))
  (:action a :parameters ?x
    :precondition (p ?x)
    :effect (not (p ?x))))
