from uavmap.cli import main

raise SystemExit(main())
