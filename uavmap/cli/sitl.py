"""``uavmap sitl``: run uavmap's MAVLink simulator (ArduCopter GUIDED semantics) in the foreground."""

from __future__ import annotations

import argparse
import errno


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``sitl`` sub-command."""
    from sims.cli import add_sim_arguments

    p = sub.add_parser("sitl", help="run the MAVLink vehicle simulator (tcpin:127.0.0.1:5760)",
                       description="A MAVLink 2 quadrotor with ArduCopter GUIDED semantics, on ArduPilot "
                                   "SITL's endpoints: fly it with uavmap, mavsdk, MAVProxy or a GCS.")
    p.add_argument("--field", metavar="FILE",
                   help="field TOML: take off from its home plot (needs [field.geo]; default: --home)")
    add_sim_arguments(p)
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Start the simulator and serve until interrupted."""
    from sims.cli import config_from_args, serve
    from uavmap.cli.args import check_sim_args
    from uavmap.errors import InputError
    from uavmap.field import load_field

    check_sim_args(args)
    if args.record is not None:
        from uavmap.files import check_regular

        check_regular(args.record, "record", "--record")
        from pathlib import Path

        from uavmap.files import check_folder

        check_folder(Path(args.record).parent, "--record", "record")
        if not Path(args.record).parent.is_dir():
            raise InputError("no such folder for the record file", Path(args.record).parent,
                             field="--record")
        from uavmap.files import write_error

        try:  # a folder we may not write into (/sys, /proc) is the record's fault, not the port's
            with open(args.record, "a", encoding="utf-8"):
                pass
        except OSError as e:
            raise write_error(e, args.record, "--record") from None
    home = None
    if args.field and args.home:
        raise InputError("the home is the --field file's home plot: drop --home or --field", field="--home")
    if args.field:
        field = load_field(args.field)
        from uavmap.movement import load_wind

        load_wind(args.field)  # a bad [wind] table is refused here too, though the simulator's is --wind
        if field.geo is None:
            raise InputError("the field has no geo-reference: add a [field.geo] table with lat and lon "
                             "(degrees) to its TOML file", args.field, field="field.geo")
        home = field.wgs84(field.home)
    try:
        cfg = config_from_args(args, home)
    except ValueError as e:
        raise InputError(str(e)) from None
    try:
        return serve(cfg)
    except OSError as e:  # an address this machine does not have is the host's fault, not the port's
        host_fault = e.errno in (errno.EADDRNOTAVAIL, errno.EAFNOSUPPORT) or e.errno is None
        flag = "--host" if host_fault else "--port"
        raise InputError(f"cannot open {' '.join(cfg.endpoints)}: {e.strerror or e}", field=flag) from None
