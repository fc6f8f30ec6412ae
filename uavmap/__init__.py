"""uavmap: map weed abundance in a crop field with an autonomous UAV that replans online.

The data flow reads from the module names::

    field -> mrf -> belief -> gains -> pddl -> planning -> mission (vehicle) -> metrics/report
"""

__version__ = "0.1.0"
