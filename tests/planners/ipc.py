"""Generators of classical IPC-style instances (blocksworld, gripper, logistics) as PDDL text.

The domains are the standard STRIPS encodings of the International Planning Competition
(blocksworld 4-operator, gripper, typed logistics); instances are drawn from a seed, so a
benchmark or a test can ask for ``blocksworld(25, seed=0)`` and get the same problem every time.

Examples
--------
>>> domain, problem = gripper(4)
>>> "(:action pick" in domain and "ball4" in problem
True
"""

from __future__ import annotations

import random

BLOCKSWORLD = """(define (domain blocksworld)
  (:requirements :strips)
  (:predicates (clear ?x) (on-table ?x) (arm-empty) (holding ?x) (on ?x ?y))
  (:action pickup :parameters (?ob)
    :precondition (and (clear ?ob) (on-table ?ob) (arm-empty))
    :effect (and (holding ?ob) (not (clear ?ob)) (not (on-table ?ob)) (not (arm-empty))))
  (:action putdown :parameters (?ob)
    :precondition (holding ?ob)
    :effect (and (clear ?ob) (arm-empty) (on-table ?ob) (not (holding ?ob))))
  (:action stack :parameters (?ob ?underob)
    :precondition (and (clear ?underob) (holding ?ob))
    :effect (and (arm-empty) (clear ?ob) (on ?ob ?underob) (not (clear ?underob)) (not (holding ?ob))))
  (:action unstack :parameters (?ob ?underob)
    :precondition (and (on ?ob ?underob) (clear ?ob) (arm-empty))
    :effect (and (holding ?ob) (clear ?underob) (not (on ?ob ?underob)) (not (clear ?ob))
                 (not (arm-empty)))))
"""

GRIPPER = """(define (domain gripper)
  (:requirements :strips :typing)
  (:types room ball gripper)
  (:predicates (at-robby ?r - room) (at ?b - ball ?r - room) (free ?g - gripper)
               (carry ?o - ball ?g - gripper))
  (:action move :parameters (?from ?to - room)
    :precondition (at-robby ?from)
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick :parameters (?obj - ball ?room - room ?g - gripper)
    :precondition (and (at ?obj ?room) (at-robby ?room) (free ?g))
    :effect (and (carry ?obj ?g) (not (at ?obj ?room)) (not (free ?g))))
  (:action drop :parameters (?obj - ball ?room - room ?g - gripper)
    :precondition (and (carry ?obj ?g) (at-robby ?room))
    :effect (and (at ?obj ?room) (free ?g) (not (carry ?obj ?g)))))
"""

LOGISTICS = """(define (domain logistics)
  (:requirements :strips :typing)
  (:types truck airplane - vehicle package vehicle - physobj airport location - place city place physobj)
  (:predicates (in-city ?loc - place ?city - city) (at ?obj - physobj ?loc - place)
               (in ?pkg - package ?veh - vehicle))
  (:action load-truck :parameters (?pkg - package ?truck - truck ?loc - place)
    :precondition (and (at ?truck ?loc) (at ?pkg ?loc))
    :effect (and (not (at ?pkg ?loc)) (in ?pkg ?truck)))
  (:action load-airplane :parameters (?pkg - package ?airplane - airplane ?loc - place)
    :precondition (and (at ?pkg ?loc) (at ?airplane ?loc))
    :effect (and (not (at ?pkg ?loc)) (in ?pkg ?airplane)))
  (:action unload-truck :parameters (?pkg - package ?truck - truck ?loc - place)
    :precondition (and (at ?truck ?loc) (in ?pkg ?truck))
    :effect (and (not (in ?pkg ?truck)) (at ?pkg ?loc)))
  (:action unload-airplane :parameters (?pkg - package ?airplane - airplane ?loc - place)
    :precondition (and (in ?pkg ?airplane) (at ?airplane ?loc))
    :effect (and (not (in ?pkg ?airplane)) (at ?pkg ?loc)))
  (:action drive-truck :parameters (?truck - truck ?loc-from - place ?loc-to - place ?city - city)
    :precondition (and (at ?truck ?loc-from) (in-city ?loc-from ?city) (in-city ?loc-to ?city))
    :effect (and (not (at ?truck ?loc-from)) (at ?truck ?loc-to)))
  (:action fly-airplane :parameters (?airplane - airplane ?loc-from - airport ?loc-to - airport)
    :precondition (at ?airplane ?loc-from)
    :effect (and (not (at ?airplane ?loc-from)) (at ?airplane ?loc-to))))
"""


def _towers(blocks: list[str], rng: random.Random) -> list[list[str]]:
    """A random partition of ``blocks`` into towers (bottom first)."""
    order = list(blocks)
    rng.shuffle(order)
    towers: list[list[str]] = []
    for b in order:
        if towers and rng.random() < 0.7:
            rng.choice(towers).append(b)
        else:
            towers.append([b])
    return towers


def _tower_facts(towers: list[list[str]]) -> list[str]:
    facts = []
    for t in towers:
        facts.append(f"(on-table {t[0]})")
        facts.extend(f"(on {a} {b})" for b, a in zip(t, t[1:]))
        facts.append(f"(clear {t[-1]})")
    return facts


def blocksworld(n: int, seed: int = 0) -> tuple[str, str]:
    """Blocksworld with ``n`` blocks: random initial and goal towers.

    Returns
    -------
    (str, str)
        Domain and problem PDDL text.
    """
    rng = random.Random(seed)
    blocks = [f"b{i}" for i in range(1, n + 1)]
    init = _tower_facts(_towers(blocks, rng)) + ["(arm-empty)"]
    goal = [f for f in _tower_facts(_towers(blocks, rng)) if f.startswith("(on ")]
    problem = (f"(define (problem bw-{n}-{seed}) (:domain blocksworld)\n  (:objects {' '.join(blocks)})\n"
               f"  (:init {' '.join(init)})\n  (:goal (and {' '.join(goal)})))\n")
    return BLOCKSWORLD, problem


def gripper(n: int) -> tuple[str, str]:
    """Gripper with ``n`` balls to carry from room A to room B with two grippers."""
    balls = [f"ball{i}" for i in range(1, n + 1)]
    init = ["(at-robby rooma)", "(free left)", "(free right)"] + [f"(at {b} rooma)" for b in balls]
    goal = [f"(at {b} roomb)" for b in balls]
    problem = (f"(define (problem gripper-{n}) (:domain gripper)\n"
               f"  (:objects rooma roomb - room {' '.join(balls)} - ball left right - gripper)\n"
               f"  (:init {' '.join(init)})\n  (:goal (and {' '.join(goal)})))\n")
    return GRIPPER, problem


def logistics(cities: int, places: int, packages: int, airplanes: int, seed: int = 0) -> tuple[str, str]:
    """Logistics: ``cities`` cities of ``places`` places (one airport each), one truck per city."""
    rng = random.Random(seed)
    objs: dict[str, list[str]] = {"city": [], "location": [], "airport": [], "truck": [], "airplane": [],
                                  "package": []}
    init = []
    all_places = []
    for c in range(1, cities + 1):
        objs["city"].append(f"c{c}")
        objs["airport"].append(f"c{c}-air")
        here = [f"c{c}-air"]
        for p in range(1, places):
            objs["location"].append(f"c{c}-p{p}")
            here.append(f"c{c}-p{p}")
        init.extend(f"(in-city {p} c{c})" for p in here)
        objs["truck"].append(f"t{c}")
        init.append(f"(at t{c} {rng.choice(here)})")
        all_places.extend(here)
    for a in range(1, airplanes + 1):
        objs["airplane"].append(f"a{a}")
        init.append(f"(at a{a} {rng.choice(objs['airport'])})")
    goal = []
    for k in range(1, packages + 1):
        objs["package"].append(f"pk{k}")
        start, end = rng.sample(all_places, 2)
        init.append(f"(at pk{k} {start})")
        goal.append(f"(at pk{k} {end})")
    objects = " ".join(f"{' '.join(v)} - {t}" for t, v in objs.items() if v)
    problem = (f"(define (problem logistics-{cities}-{places}-{packages}-{seed}) (:domain logistics)\n"
               f"  (:objects {objects})\n  (:init {' '.join(init)})\n  (:goal (and {' '.join(goal)})))\n")
    return LOGISTICS, problem
