; uav-coverage.pddl with no-fly plots (examples/domains/no-fly/): a predicate (no-fly ?p), set from
; the field TOML's [pddl.facts], that no goto may enter and no observe may take place over. With
; --movement grid every goto is one plot side (4-neighbour links), so no flight crosses a no-fly plot.
;   uavmap mission --field examples/domains/no-fly/field.toml --domain examples/domains/no-fly/domain.pddl
(define (domain uav-coverage-no-fly)
  (:requirements :typing :negative-preconditions :conditional-effects :numeric-fluents)
  (:types plot)
  (:predicates
    (at ?p - plot)             ; the UAV is over ?p
    (observed ?p - plot)       ; a picture of ?p was taken
    (link ?p ?q - plot)        ; static: the UAV may fly from ?p to ?q
    (informs ?p ?q - plot)     ; static: observing ?p removes some of ?q's uncertainty
    (no-fly ?p - plot))        ; static: the UAV may not fly over ?p (set in the field TOML)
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
    :precondition (and (at ?from) (link ?from ?to) (not (no-fly ?to))
                       (<= (+ (flown) (+ (dist ?from ?to) (home-dist ?to))) (budget)))
    :effect (and (not (at ?from)) (at ?to)
                 (increase (flown) (dist ?from ?to))))

  (:action observe
    :parameters (?p - plot)
    :precondition (and (at ?p) (not (observed ?p)) (not (no-fly ?p))
                       (<= (+ (flown) (+ (observe-cost ?p) (home-dist ?p))) (budget)))
    :effect (and (observed ?p)
                 (increase (flown) (observe-cost ?p))
                 (forall (?q - plot)
                   (when (informs ?p ?q)
                     (and (increase (collected) (* (share ?p ?q) (uncertainty ?q)))
                          (decrease (uncertainty ?q) (* (share ?p ?q) (uncertainty ?q))))))))
)
