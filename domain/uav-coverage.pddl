; UAV crop-field mapping: coverage, the domain the default mission (`planning`) flies.
;
; Every episode of a mission is one problem of this domain: the plan chooses which plots to observe
; and in what order, for the whole budget left, and maximises the uncertainty its observations are
; expected to remove from the map.
;
; (uncertainty ?q) is the chance the map is wrong at plot ?q now: 1 - max_k P(x_q = k | observations
; so far), 0 on observed plots. Observing ?p removes the share (share ?p ?q) of what is left of it at
; every plot ?q that ?p informs ((informs ?p ?q): ?p itself, with share 1, and the plots around it,
; with the share an observation of ?p removes there in the prior model), and the plan collects what
; it removes. Two observations close together thus do not count the same uncertainty twice: plans
; spread their observations like a lattice where the belief is even, crowd them where it is
; uncertain, and cover the whole field when the budget affords it.
;
; (flown) is the energy spent in this episode, in metres of flight; every action increases it; no
; action may take it above (budget) while keeping enough in reserve to fly from where it ends back
; home, so no prefix of a valid plan can strand the UAV. The UAV flies along (link ?p ?q): plots
; within a few plot sides of each other; a longer flight is a chain of gotos. Observing ?p costs
; (observe-cost ?p) metres of flight (stabilising to take a picture: 1.2 plot sides under the paper
; cost model, 20 m under hover, or per plot from the field TOML's [pddl.values]).
;
; The problem generator (uavmap/pddl/coverage.py) writes the objects (every plot), (at ...),
; (observed ...), (link p q), (dist p q), (home-dist p), (observe-cost p), (informs p q),
; (share p q), (uncertainty q), (budget), (flown) = 0, (collected) = 0 and the goal (at HOME).
; Edit freely: add predicates and functions (set them from the field TOML's [pddl.facts] and
; [pddl.values]), preconditions, goals; the generator only needs the names it writes, and the
; mission flies the plan your edited domain allows, charging what it charges.
(define (domain uav-coverage)
  (:requirements :typing :negative-preconditions :conditional-effects :numeric-fluents)
  (:types plot)
  (:predicates
    (at ?p - plot)             ; the UAV is over ?p
    (observed ?p - plot)       ; a picture of ?p was taken
    (link ?p ?q - plot)        ; static: the UAV may fly from ?p to ?q
    (informs ?p ?q - plot))    ; static: observing ?p removes some of ?q's uncertainty
  (:functions
    (flown)                    ; metres flown in this episode
    (budget)                   ; metres left for this episode, home reserve included
    (dist ?p ?q - plot)        ; metres from ?p to ?q
    (home-dist ?p - plot)      ; metres from ?p back to the landing plot
    (observe-cost ?p - plot)   ; metres of flight observing ?p costs
    (share ?p ?q - plot)       ; static: share of ?q's uncertainty an observation of ?p removes
    (uncertainty ?q - plot)    ; chance the map is wrong at ?q (what observing can still remove)
    (collected))               ; uncertainty removed so far (the metric)

  (:action goto
    :parameters (?from ?to - plot)
    :precondition (and (at ?from) (link ?from ?to)
                       (<= (+ (flown) (+ (dist ?from ?to) (home-dist ?to))) (budget)))
    :effect (and (not (at ?from)) (at ?to)
                 (increase (flown) (dist ?from ?to))))

  (:action observe
    :parameters (?p - plot)
    :precondition (and (at ?p) (not (observed ?p))
                       (<= (+ (flown) (+ (observe-cost ?p) (home-dist ?p))) (budget)))
    :effect (and (observed ?p)
                 (increase (flown) (observe-cost ?p))
                 (forall (?q - plot)
                   (when (informs ?p ?q)
                     (and (increase (collected) (* (share ?p ?q) (uncertainty ?q)))
                          (decrease (uncertainty ?q) (* (share ?p ?q) (uncertainty ?q))))))))
)
