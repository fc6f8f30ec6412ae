; uav-coverage.pddl with canopy plots (examples/domains/canopy/): observing a plot under a tall canopy
; (canopy ?p) needs a slower, lower pass that costs (canopy-pass) metres more; both are set from the
; field TOML ([pddl.facts] canopy, [pddl.values] canopy-pass). The planner weighs those plots at their
; price, and the executor charges each observation exactly what this domain charges.
;   uavmap mission --field examples/domains/canopy/field.toml --domain examples/domains/canopy/domain.pddl
(define (domain uav-coverage-canopy)
  (:requirements :typing :negative-preconditions :conditional-effects :numeric-fluents)
  (:types plot)
  (:predicates
    (at ?p - plot)             ; the UAV is over ?p
    (observed ?p - plot)       ; a picture of ?p was taken
    (link ?p ?q - plot)        ; static: the UAV may fly from ?p to ?q
    (informs ?p ?q - plot)     ; static: observing ?p removes some of ?q's uncertainty
    (canopy ?p - plot))        ; static: ?p is under a tall canopy (set in the field TOML)
  (:functions
    (flown)                    ; metres flown in this episode
    (budget)                   ; metres left for this episode, home reserve included
    (dist ?p ?q - plot)        ; metres from ?p to ?q
    (home-dist ?p - plot)      ; metres from ?p back to the landing plot
    (observe-cost ?p - plot)   ; metres of flight observing ?p costs
    (share ?p ?q - plot)       ; static: share of ?q's uncertainty an observation of ?p removes
    (uncertainty ?q - plot)    ; chance the map is wrong at ?q (what observing can still remove)
    (collected)                ; uncertainty removed so far (the metric)
    (canopy-pass))             ; extra metres a slower, lower pass over a canopy plot costs

  (:action goto
    :parameters (?from ?to - plot)
    :precondition (and (at ?from) (link ?from ?to)
                       (<= (+ (flown) (+ (dist ?from ?to) (home-dist ?to))) (budget)))
    :effect (and (not (at ?from)) (at ?to)
                 (increase (flown) (dist ?from ?to))))

  (:action observe
    :parameters (?p - plot)
    :precondition (and (at ?p) (not (observed ?p))
                       (<= (+ (flown) (+ (observe-cost ?p) (+ (canopy-pass) (home-dist ?p)))) (budget)))
    :effect (and (observed ?p)
                 (increase (flown) (observe-cost ?p))
                 (when (canopy ?p) (increase (flown) (canopy-pass)))
                 (forall (?q - plot)
                   (when (informs ?p ?q)
                     (and (increase (collected) (* (share ?p ?q) (uncertainty ?q)))
                          (decrease (uncertainty ?q) (* (share ?p ?q) (uncertainty ?q))))))))
)
