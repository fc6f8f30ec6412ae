"""``python -m sims``: uavmap's MAVLink simulator in the foreground (see :mod:`sims.cli`)."""

from sims.cli import main

raise SystemExit(main())
