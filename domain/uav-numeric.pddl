; UAV crop-field mapping: numeric domain (the paper's model plus a home reserve).
;
; A UAV stands over a plot. `goto` flies to another plot it is linked to, `observe` takes a picture
; of the plot below: the plot becomes observed and every plot near it (itself and its 4-neighbours)
; becomes covered -- the paper's causal link between an observation and its neighbours.
; (flown) is the distance flown in this episode, in metres; every action increases it; no action may
; take it above (budget) while keeping enough in reserve to fly from where it ends back home.
; Observing costs (observe-cost) metres of flight: stabilising to take a picture.
;
; The problem generator (uavmap/pddl/generator.py) writes the objects and facts for two movement models:
;   grid   -- objects are all plots, (link p q) for 4-neighbours, (dist p q) = plot side
;             (the shipped grid form, uav-numeric-grid.pddl, moves by one (step) instead);
;   direct -- objects are the plots that matter (UAV, home, goals), every pair linked,
;             (dist p q) = straight-line metres.
; Edit freely: the generator only needs the names it writes (listed in docs/pddl.md, "Editing a domain").
(define (domain uav-mapping)
  (:requirements :typing :negative-preconditions :conditional-effects :numeric-fluents)
  (:types plot)
  (:predicates
    (at ?p - plot)             ; the UAV is over ?p
    (observed ?p - plot)       ; a picture of ?p was taken
    (covered ?p - plot)        ; ?p or one of its neighbours was observed
    (near ?p ?q - plot)        ; static: ?q is ?p or a 4-neighbour of ?p
    (link ?p ?q - plot))       ; static: the UAV may fly from ?p to ?q
  (:functions
    (flown)                    ; metres flown in this episode
    (budget)                   ; metres left for this episode, home reserve included
    (dist ?p ?q - plot)        ; metres from ?p to ?q
    (home-dist ?p - plot)      ; metres from ?p back to the take-off plot
    (observe-cost))            ; metres of flight one observation costs

  (:action goto
    :parameters (?from ?to - plot)
    :precondition (and (at ?from) (link ?from ?to)
                       (<= (+ (flown) (+ (dist ?from ?to) (home-dist ?to))) (budget)))
    :effect (and (not (at ?from)) (at ?to)
                 (increase (flown) (dist ?from ?to))))

  (:action observe
    :parameters (?p - plot)
    :precondition (and (at ?p) (not (observed ?p))
                       (<= (+ (flown) (+ (observe-cost) (home-dist ?p))) (budget)))
    :effect (and (observed ?p)
                 (forall (?q - plot) (when (near ?p ?q) (covered ?q)))
                 (increase (flown) (observe-cost))))
)
