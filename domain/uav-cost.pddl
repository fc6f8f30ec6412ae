; UAV crop-field mapping: classical variant with action costs only (no numeric fluents).
;
; The same model as uav-numeric.pddl for planners without numeric fluents (Fast Downward, SymK):
; every action adds its length to (total-cost) and the plan minimises it. There is no budget here:
; the bridge (uavmap/planning/planner.py) checks the plan against the budget and the home reserve itself,
; and drops the lowest-gain goal and replans when a plan does not fit.
; Costs are integers (Fast Downward and SymK refuse fractional costs): DECIMETRES, not metres.
(define (domain uav-mapping-cost)
  (:requirements :typing :negative-preconditions :conditional-effects :action-costs)
  (:types plot)
  (:predicates
    (at ?p - plot)             ; the UAV is over ?p
    (observed ?p - plot)       ; a picture of ?p was taken
    (covered ?p - plot)        ; ?p or one of its neighbours was observed
    (near ?p ?q - plot)        ; static: ?q is ?p or a 4-neighbour of ?p
    (link ?p ?q - plot))       ; static: the UAV may fly from ?p to ?q
  (:functions
    (total-cost) - number      ; decimetres flown (the metric)
    (dist ?p ?q - plot) - number   ; decimetres from ?p to ?q
    (observe-cost) - number)   ; decimetres of flight one observation costs

  (:action goto
    :parameters (?from ?to - plot)
    :precondition (and (at ?from) (link ?from ?to))
    :effect (and (not (at ?from)) (at ?to)
                 (increase (total-cost) (dist ?from ?to))))

  (:action observe
    :parameters (?p - plot)
    :precondition (and (at ?p) (not (observed ?p)))
    :effect (and (observed ?p)
                 (forall (?q - plot) (when (near ?p ?q) (covered ?q)))
                 (increase (total-cost) (observe-cost))))
)
