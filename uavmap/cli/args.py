"""Argument types of the command line: a value no command can use is refused while parsing.

Each function is an ``argparse`` ``type=``: it turns the text into a value or raises
:class:`argparse.ArgumentTypeError`, which the parser prints as one line
(``uavmap: error: mission: argument --seed: must be an integer >= 0, got '-1'``) with exit
code 2. Checks that need two arguments together (``--speedup`` only with a MAVLink vehicle) are
functions over the parsed namespace, raising :class:`~uavmap.errors.InputError`.

Examples
--------
>>> seed("7")
7
>>> port("99999")
Traceback (most recent call last):
...
argparse.ArgumentTypeError: must be a port 0..65535, got '99999'
"""

from __future__ import annotations

import argparse
import ipaddress
import math
import re
from collections.abc import Callable

from uavmap.errors import InputError

MAX_SEED = 2**32 - 1
"""Largest seed (numpy's legacy seeding and most tools take 32-bit seeds)."""


def _int(text: str, lo: int, hi: int | None, what: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be {what}, got {text!r}") from None
    if v < lo or (hi is not None and v > hi):
        raise argparse.ArgumentTypeError(f"must be {what}, got {text!r}")
    return v


def _float(text: str, ok: Callable[[float], bool], what: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be {what}, got {text!r}") from None
    if not ok(v):
        raise argparse.ArgumentTypeError(f"must be {what}, got {text!r}")
    return v


def seed(text: str) -> int:
    """A random seed: an integer ``0..2**32-1``."""
    return _int(text, 0, MAX_SEED, f"an integer 0..{MAX_SEED}")


def positive_int(text: str) -> int:
    """An integer ``>= 1`` (a count)."""
    return _int(text, 1, None, "an integer >= 1")


def port(text: str) -> int:
    """A TCP/UDP port ``0..65535`` (0: any free port)."""
    return _int(text, 0, 65535, "a port 0..65535")


def positive(text: str) -> float:
    """A finite number ``> 0``."""
    return _float(text, lambda v: v > 0 and math.isfinite(v), "a finite number > 0")


def non_negative(text: str) -> float:
    """A finite number ``>= 0``."""
    return _float(text, lambda v: v >= 0 and math.isfinite(v), "a finite number >= 0")


def non_negative_or_inf(text: str) -> float:
    """A number ``>= 0``, ``inf`` allowed (a budget without limit), NaN refused."""
    return _float(text, lambda v: v >= 0, "a number >= 0 (or inf)")


MAX_SPEEDUP = 1000.0
"""Fastest simulator clock: it steps physics every 50 simulated ms, 20,000 steps a wall second here,
which is about what one core keeps up with (a faster clock never yields, even to SIGTERM)."""


def speedup(text: str) -> float:
    """A simulator speed-up: a number in ``(0, MAX_SPEEDUP]``."""
    return _float(text, lambda v: 0 < v <= MAX_SPEEDUP, f"a number > 0 and at most {MAX_SPEEDUP:g}")


def fraction(text: str) -> float:
    """A share in ``(0, 1]``."""
    return _float(text, lambda v: 0 < v <= 1, "a fraction in (0, 1]")


def probability(text: str) -> float:
    """A probability in ``[0, 1)`` (a packet-loss rate)."""
    return _float(text, lambda v: 0 <= v < 1, "a probability in [0, 1)")


def host(text: str) -> str:
    """An IP address or a host name (RFC 1123 labels); ``999.1.1.1`` is neither."""
    if not valid_host(text):
        raise argparse.ArgumentTypeError(f"must be an IP address or a host name, got {text!r}")
    return text


def valid_host(text: str) -> bool:
    """Whether ``text`` is an IPv4/IPv6 address or a well-formed host name."""
    try:
        ipaddress.ip_address(text.strip("[]"))
        return True
    except ValueError:
        pass
    if re.fullmatch(r"[0-9.]+", text):
        return False  # looks like an IPv4 address but is not one (999.1.1.1, 1.2.3)
    labels = text.rstrip(".").split(".")
    return bool(text) and len(text) <= 253 and all(
        re.fullmatch(r"[A-Za-z0-9](?:[A-Za-z0-9-]{0,61}[A-Za-z0-9])?", lab) for lab in labels)


def host_port(text: str) -> tuple[str, int]:
    """``HOST:PORT`` split and checked, naming which half is wrong."""
    h, sep, p = text.rpartition(":")
    if not sep:
        raise argparse.ArgumentTypeError(f"must be HOST:PORT, got {text!r}")
    if not valid_host(h):
        raise argparse.ArgumentTypeError(f"host {h!r} is not an IP address or a host name (in {text!r})")
    try:
        return h, port(p)
    except argparse.ArgumentTypeError:
        raise argparse.ArgumentTypeError(f"port {p!r} must be 0..65535 (in {text!r})") from None


def udp_target(text: str) -> str:
    """``HOST:PORT`` of a listening GCS, or ``none``."""
    if text.lower() == "none":
        return text
    host_port(text)
    return text


CONNECTION_SCHEMES = ("tcp", "tcpin", "udp", "udpin", "udpout", "udpbcast")
"""pymavlink network connection schemes (``scheme:HOST:PORT``)."""


def connection(text: str) -> str:
    """A vehicle to connect to: ``SCHEME:HOST:PORT`` (pymavlink's), a serial device, ``sitl`` or
    ``ardupilot[:I]`` (see :func:`uavmap.vehicle.open_vehicle`)."""
    if text.startswith(("/dev/", "COM")) or text in ("kinematic", "sitl") \
            or re.fullmatch(r"ardupilot(:\d{1,3})?", text):
        return text
    scheme, sep, rest = text.partition(":")
    if not sep or scheme.lower() not in CONNECTION_SCHEMES:
        raise argparse.ArgumentTypeError(
            f"must be SCHEME:HOST:PORT with SCHEME one of {', '.join(CONNECTION_SCHEMES)}, got {text!r}")
    host_port(rest)
    return text


# ---------------------------------------------------------------------- checks across arguments
def refuse_unused(given: dict[str, bool], needs: str) -> None:
    """Refuse options that only act with another one (``needs``), naming the first one given.

    Parameters
    ----------
    given : dict
        Option name to whether the user gave it.
    needs : str
        The option that makes them act, for the message (``"--vehicle mavlink"``).
    """
    for name, was_given in given.items():
        if was_given:
            raise InputError(f"only acts with {needs}; add {needs} or drop {name}", field=name)


def check_sim_args(ns: argparse.Namespace) -> None:
    """Check the options of ``uavmap sitl`` (added by :mod:`sims`) before the simulator starts.

    Each wrong value is one :class:`~uavmap.errors.InputError` naming its option: a port outside
    0..65535, a host that is no address or name, an infinite speed-up (the simulated clock would
    never yield), a home off the globe, a negative or NaN battery or PreArm time.
    """
    checks: list[tuple[str, str, Callable[[str], object]]] = [
        ("--port", "port", port), ("--host", "host", host), ("--udpout", "udpout", udp_target),
        ("--speedup", "speedup", speedup), ("--speed", "speed", cruise_speed),
        ("--loss", "loss", probability),
        ("--battery-m", "battery_m", positive), ("--prearm-seconds", "prearm_seconds", prearm_seconds),
        ("--seed", "seed", seed), ("--home", "home", home_point), ("--wind", "wind", wind),
    ]
    for flag, attr, check in checks:
        value = getattr(ns, attr, None)
        if value is None:
            continue
        try:
            check(str(value))
        except argparse.ArgumentTypeError as e:
            raise InputError(str(e), field=flag) from None
    if getattr(ns, "seed", None) is not None and not getattr(ns, "loss", 0.0):
        raise InputError("seeds the packet loss, and --loss is 0: drop --seed or give --loss", field="--seed")
    if getattr(ns, "wind_seed", None) is not None and not _gusty(getattr(ns, "wind", None)):
        raise InputError("seeds the gusts, and no --wind with a gust is given: drop --wind-seed or give "
                         "--wind SPEED@DIR:GUST", field="--wind-seed")


MAX_PREARM_S = 3_600.0
"""Longest PreArm wait the simulator takes, seconds (ArduPilot's checks pass within a minute)."""


def prearm_seconds(text: str) -> float:
    """Simulated seconds after boot during which arming is refused: in ``[0, MAX_PREARM_S]``."""
    return _float(text, lambda v: 0 <= v <= MAX_PREARM_S, f"seconds in 0..{MAX_PREARM_S:g}")


def _gusty(text: str | None) -> bool:
    """Whether a ``--wind`` value has a gust (its seed then matters)."""
    if not text or ":" not in text:
        return False
    try:
        return float(text.rsplit(":", 1)[1]) > 0
    except ValueError:
        return True  # the --wind check names the bad value


def home_point(text: str) -> tuple[float, ...]:
    """``LAT,LON`` or ``LAT,LON,AMSL``: degrees on the globe and metres, all finite."""
    try:
        parts = tuple(float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be LAT,LON or LAT,LON,AMSL numbers, got {text!r}") from None
    if len(parts) not in (2, 3) or not all(math.isfinite(v) for v in parts):
        raise argparse.ArgumentTypeError(f"must be LAT,LON or LAT,LON,AMSL finite numbers, got {text!r}")
    if not (-90 <= parts[0] <= 90 and -180 <= parts[1] <= 180):
        raise argparse.ArgumentTypeError(f"latitude must be in -90..90, longitude in -180..180, got {text!r}")
    if len(parts) == 3 and not -500.0 <= parts[2] <= 9000.0:
        raise argparse.ArgumentTypeError(f"AMSL must be in -500..9000 m (the Dead Sea to Everest), "
                                         f"got {text!r}")
    return parts


def cruise_speed(text: str) -> float:
    """A cruise speed in ``(0, MAX_SPEED_MPS]`` m/s (the simulator obeys no faster one)."""
    from uavmap.vehicle.ardupilot import MAX_SPEED_MPS

    return _float(text, lambda v: 0 < v <= MAX_SPEED_MPS, f"a speed > 0 and at most {MAX_SPEED_MPS:g} m/s")


def wind(text: str) -> str:
    """A wind ``SPEED@DIRECTION[:GUST]`` (m/s, meteorological degrees from, m/s), checked and kept as text.

    >>> wind("8@270:2")
    '8@270:2'
    """
    from uavmap.movement import Wind

    try:
        w = Wind.parse(text)
    except InputError as e:
        raise argparse.ArgumentTypeError(e.message) from None
    if w.speed_mps + w.gust_mps > MAX_WIND_MPS:
        raise argparse.ArgumentTypeError(f"a wind of {w.speed_mps:g} m/s (gusts {w.gust_mps:g}) is beyond "
                                         f"the {MAX_WIND_MPS:g} m/s anything flies in")
    return text


MAX_WIND_MPS = 100.0
"""Strongest wind (mean plus gust) ``--wind`` takes: beyond any storm a UAV meets; 1e308 overflowed
the leg costs and was refused by the planner after take-off, blaming ``--planner``."""


def add_wind_options(p: argparse.ArgumentParser, replan: bool = True) -> None:
    """The wind options of ``mission`` and ``benchmark``, in one block (docs/wind.md)."""
    p.add_argument("--wind", type=wind, default=None, metavar="SPEED@DIR[:GUST]",
                   help="the forecast planned on: m/s @ degrees the wind blows from, e.g. 6@270 "
                        "(default: the field file's [wind] table, else calm)")
    p.add_argument("--wind-met", type=wind, default=None, metavar="SPEED@DIR[:GUST]",
                   help="the wind the simulated vehicle flies in, with gusts (default: the forecast)")
    if replan:
        p.add_argument("--wind-seed", type=seed, default=None, metavar="S",
                       help="seed of the met wind's gusts (default: the mission's --seed)")
        p.add_argument("--wind-replan", type=non_negative_or_inf, default=None, metavar="M/S",
                       help="replan when the vehicle's wind estimate moves more than this from the "
                            "wind planned on (default 1.5; inf: never, a wind-blind mission)")


STRATEGY_LIST = "{strategies}"
"""Placed in a help text, replaced by :func:`strategy_list` when the help is shown (``--help`` only:
reading the registry imports :mod:`uavmap.mission`, which other commands need not pay for)."""


def strategy_list() -> str:
    """Every strategy of :data:`uavmap.mission.STRATEGIES`, the ones that need a camera with altitudes
    said apart (the campaign's camera strategies not flown with the one-plot camera)."""
    from uavmap.campaign.camera import CAMERA_STRATEGIES
    from uavmap.mission import STRATEGIES
    from uavmap.mission.strategies import PLOT_STRATEGIES

    camera = [s for s in STRATEGIES if s in CAMERA_STRATEGIES and s not in PLOT_STRATEGIES]
    plain = sorted((s for s in STRATEGIES if s not in camera), key=lambda s: s != "planning")
    return f"{' | '.join(plain)}; with a camera with altitudes (--camera) also {' | '.join(camera)}"
