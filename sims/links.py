"""MAVLink transports for the simulator: TCP server, UDP out/in, packet loss and signing.

The simulator is one autopilot with several links, like ArduPilot SITL (``tcpin`` on 5760 and an
``udpout`` to a listening GCS on 14550). Each peer has its own pymavlink codec, so sequence numbers,
parse state and signing streams are per link. Loss is injected per MAVLink packet, in both
directions, with a seeded generator so a test run is reproducible.

Examples
--------
>>> hub = LinkHub(["tcpin:127.0.0.1:0"])
>>> hub.bound[0].startswith("tcpin:127.0.0.1:")
True
>>> hub.close()
"""

from __future__ import annotations

import random
import select
import socket
import time
from dataclasses import dataclass, field
from typing import Any

from pymavlink.dialects.v20 import ardupilotmega as mavlink

SIGNING_EPOCH = 1420070400
"""MAVLink2 signing timestamps count 10 microsecond units from 2015-01-01 UTC."""


def signing_timestamp() -> int:
    """The current MAVLink2 signing timestamp (10 us units since 2015)."""
    return int((max(time.time(), SIGNING_EPOCH) - SIGNING_EPOCH) * 100_000)


@dataclass
class LinkStats:
    """Counters over every link of a hub."""

    rx_packets: int = 0
    rx_lost: int = 0
    tx_packets: int = 0
    tx_lost: int = 0
    tx_dropped: int = 0
    bad_data: int = 0
    unknown: int = 0
    unsigned_refused: int = 0

    def as_dict(self) -> dict[str, int]:
        """The counters by name."""
        return dict(self.__dict__)


class _Writer:
    """A file-like sink pymavlink's codec writes packed packets to; it drops some on purpose."""

    def __init__(self, peer: Peer) -> None:
        self.peer = peer

    def write(self, buf: bytes) -> None:
        self.peer.transmit(bytes(buf))


@dataclass(eq=False)
class Peer:
    """One remote end: a TCP client, or a UDP address."""

    hub: LinkHub
    kind: str
    sock: socket.socket
    address: tuple[str, int] | None = None
    mav: Any = None
    alive: bool = True
    mission_int: bool = False
    extra: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.mav = mavlink.MAVLink(_Writer(self), srcSystem=self.hub.sysid, srcComponent=self.hub.compid)
        self.mav.robust_parsing = True
        if self.hub.secret_key is not None:
            s = self.mav.signing
            s.secret_key = self.hub.secret_key
            s.sign_outgoing = True
            s.link_id = len(self.hub.peers) % 256
            s.timestamp = signing_timestamp()
            # accept unsigned packets at parse time; the simulator decides what they may do
            s.allow_unsigned_callback = lambda _mav, _msgid: True

    def transmit(self, buf: bytes) -> None:
        """Send one packed packet, unless the injected loss eats it."""
        hub = self.hub
        if not self.alive or hub.cut_until > time.monotonic():
            hub.stats.tx_lost += 1
            return
        if hub.loss > 0 and hub.rng.random() < hub.loss:
            hub.stats.tx_lost += 1
            return
        try:
            if self.kind == "tcp":
                self.sock.send(buf)
            else:
                assert self.address is not None
                self.sock.sendto(buf, self.address)
            hub.stats.tx_packets += 1
        except BlockingIOError:
            hub.stats.tx_dropped += 1
        except OSError:
            hub.stats.tx_dropped += 1
            if self.kind == "tcp":
                self.alive = False

    def send(self, msg: Any) -> None:
        """Encode and send a message on this link."""
        try:
            self.mav.send(msg)
        except Exception:  # a bad field value must never take the simulator down
            self.hub.stats.tx_dropped += 1


def _parse_endpoint(spec: str) -> tuple[str, str, int]:
    kind, _, rest = spec.partition(":")
    host, _, port = rest.rpartition(":")
    if kind not in ("tcpin", "udpout", "udpin") or not host or not port.isdigit():
        raise ValueError(f"bad endpoint {spec!r}: use tcpin:HOST:PORT, udpout:HOST:PORT or udpin:HOST:PORT")
    return kind, host, int(port)


class LinkHub:
    """All the simulator's links: listening sockets, their peers, loss and signing.

    Parameters
    ----------
    endpoints : list of str
        ``tcpin:HOST:PORT`` (a server accepting any number of clients), ``udpout:HOST:PORT`` (send
        to a listening GCS, and hear its replies) or ``udpin:HOST:PORT`` (answer whoever sends).
        Port 0 binds a free port; :attr:`bound` tells which.
    loss : float
        Probability of dropping each packet, in each direction.
    seed : int
        Seed of the loss generator.
    secret_key : bytes, optional
        MAVLink2 signing key: outgoing packets are signed, and each incoming packet's
        ``_signed`` flag tells whether it carried a good signature.
    sysid, compid : int
        Our system and component ids.
    """

    def __init__(self, endpoints: list[str], loss: float = 0.0, seed: int = 0,
                 secret_key: bytes | None = None, sysid: int = 1, compid: int = 1) -> None:
        self.loss = float(loss)
        self.rng = random.Random(seed)
        self.secret_key = secret_key
        self.sysid, self.compid = sysid, compid
        self.stats = LinkStats()
        self.peers: list[Peer] = []
        self.cut_until = 0.0
        self.connected = False
        """Whether a client ever connected (a TCP client, or a UDP packet received)."""
        self._listeners: list[socket.socket] = []
        self._udp: dict[socket.socket, str] = {}
        self.bound: list[str] = []
        try:
            for spec in endpoints:
                self._open(spec)
        except Exception:
            self.close()
            raise

    def _open(self, spec: str) -> None:
        kind, host, port = _parse_endpoint(spec)
        if kind == "tcpin":
            s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            s.bind((host, port))
            s.listen(8)
            s.setblocking(False)
            self._listeners.append(s)
            self.bound.append(f"tcpin:{host}:{s.getsockname()[1]}")
        else:
            s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            s.setblocking(False)
            if kind == "udpin":
                s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
                s.bind((host, port))
                self.bound.append(f"udpin:{host}:{s.getsockname()[1]}")
            else:
                s.bind(("127.0.0.1" if host.startswith("127.") else "0.0.0.0", 0))
                self.peers.append(Peer(self, "udp", s, (host, port)))
                self.bound.append(f"udpout:{host}:{port}")
            self._udp[s] = kind

    # ------------------------------------------------------------------ receiving
    def poll(self, timeout_s: float) -> list[tuple[Peer, Any]]:
        """Wait up to ``timeout_s`` for input; return the messages that survived loss and parsing."""
        socks = self._listeners + list(self._udp) + [p.sock for p in self.peers if p.kind == "tcp"]
        try:
            ready, _, _ = select.select(socks, [], [], max(timeout_s, 0.0))
        except (OSError, ValueError):
            self._reap()
            return []
        out: list[tuple[Peer, Any]] = []
        for s in ready:
            if s in self._listeners:
                self._accept(s)
            elif s in self._udp:
                self._read_udp(s, out)
            else:
                peer = next((p for p in self.peers if p.sock is s), None)
                if peer is not None:
                    self._read_tcp(peer, out)
        self._reap()
        return out

    def _accept(self, listener: socket.socket) -> None:
        try:
            conn, _addr = listener.accept()
        except OSError:
            return
        conn.setblocking(False)
        conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        self.peers.append(Peer(self, "tcp", conn))
        self.connected = True

    def _read_tcp(self, peer: Peer, out: list[tuple[Peer, Any]]) -> None:
        try:
            data = peer.sock.recv(65536)
        except BlockingIOError:
            return
        except OSError:
            data = b""
        if not data:
            peer.alive = False
            return
        self._decode(peer, data, out)

    def _read_udp(self, s: socket.socket, out: list[tuple[Peer, Any]]) -> None:
        for _ in range(64):
            try:
                data, addr = s.recvfrom(65536)
            except (BlockingIOError, OSError):
                return
            peer = next((p for p in self.peers if p.sock is s and p.address == addr), None)
            if peer is None:
                if self._udp[s] == "udpout":
                    peer = next((p for p in self.peers if p.sock is s), None)
                    if peer is None:
                        continue
                    peer.address = addr
                else:
                    peer = Peer(self, "udp", s, addr)
                    self.peers.append(peer)
            self.connected = True
            self._decode(peer, data, out)

    def _decode(self, peer: Peer, data: bytes, out: list[tuple[Peer, Any]]) -> None:
        try:
            msgs = peer.mav.parse_buffer(data) or []
        except Exception:  # pymavlink raises on some garbage even when robust
            self.stats.bad_data += 1
            return
        cut = self.cut_until > time.monotonic()
        for m in msgs:
            kind = m.get_type()
            if kind == "BAD_DATA":
                self.stats.bad_data += 1
                continue
            if kind.startswith("UNKNOWN"):
                self.stats.unknown += 1
                continue
            if cut or (self.loss > 0 and self.rng.random() < self.loss):
                self.stats.rx_lost += 1
                continue
            self.stats.rx_packets += 1
            out.append((peer, m))

    def _reap(self) -> None:
        dead = [p for p in self.peers if not p.alive]
        for p in dead:
            self.peers.remove(p)
            try:
                p.sock.close()
            except OSError:
                pass

    # ------------------------------------------------------------------ sending
    def broadcast(self, msg: Any) -> None:
        """Send a message on every link that has somewhere to send to."""
        for p in list(self.peers):
            if p.address is not None or p.kind == "tcp":
                p.send(msg)

    def cut(self, seconds: float) -> None:
        """Drop every packet both ways for ``seconds`` of wall time (a radio link cut)."""
        self.cut_until = time.monotonic() + seconds

    def close(self) -> None:
        """Close every socket."""
        for p in self.peers:
            try:
                p.sock.close()
            except OSError:
                pass
        for s in self._listeners + list(self._udp):
            try:
                s.close()
            except OSError:
                pass
        self.peers.clear()
        self._listeners.clear()
        self._udp.clear()
