"""uavmap: map weed abundance in a crop field with an autonomous UAV that replans online.

The data flow reads from the module and package names (docs/design.md, "How it is built")::

    field -> mrf (+ readwrite/) -> belief -> gains -> pddl/ -> planning/ (+ planners/)
          -> mission/ (movement, vehicle) -> metrics, report -> campaign/
"""

__version__ = "0.1.0"
