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

MAX_TCP_CLIENTS = 32
"""TCP clients that talk (sent a MAVLink packet) served at once: a GCS, a mission, MAVProxies, with
room to spare; when a 33rd starts talking, the stalest talker (oldest last packet) makes room."""

SILENT_SLOTS = 16
"""TCP connections that have not sent a MAVLink packet yet, held at once: a newcomer beyond them
takes the place of the oldest silent one. A flood of idle connections churns only these slots."""

BURST_FACTOR = 8
"""Silent connections held at most, in slots, while a burst of newcomers waits to be read."""

IDLE_TIMEOUT_S = 30.0
"""Wall seconds of silence after which a TCP client is dropped (GCS heartbeat: 1 s)."""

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
    tcp_dropped: int = 0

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
    last_rx: float = field(default_factory=time.monotonic)
    since: float = field(default_factory=time.monotonic)
    talked: bool = False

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
    max_clients : int
        TCP clients that talk served at once. The policy, so that a new ground station always gets in
        (its first packet makes it a talker, and it hears the next heartbeat) whatever the mix:

        - every connection is accepted as *silent*; beyond ``silent_slots`` silent ones, the oldest
          silent one that had a poll round to speak in is closed (a flood of idle connections pushes
          out only idle connections; a burst larger than the slots is held, up to
          :data:`BURST_FACTOR` times them, until every connection of it had a round to be read and
          greeted, then trimmed oldest first: the ground station that comes after the burst gets in);
        - a silent client that sends a MAVLink packet becomes a *talker*; beyond ``max_clients``
          talkers, the stalest talker (the one whose last packet is oldest) is closed.
    silent_slots : int
        Connections held before their first MAVLink packet (see ``max_clients``).
    idle_s : float
        A TCP client silent this long (wall seconds) is dropped; a GCS heartbeats at 1 Hz.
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
                 secret_key: bytes | None = None, sysid: int = 1, compid: int = 1,
                 max_clients: int = MAX_TCP_CLIENTS, idle_s: float = IDLE_TIMEOUT_S,
                 silent_slots: int = SILENT_SLOTS) -> None:
        self.max_clients = int(max_clients)
        self.silent_slots = max(1, int(silent_slots))
        self._round = 0
        """Polls so far; a connection taken in this one has not had a chance to speak yet."""
        self.idle_s = float(idle_s)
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
            s.listen(64)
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
        poller = select.poll()  # not select(): no FD_SETSIZE ceiling on descriptor numbers
        by_fd: dict[int, socket.socket] = {}
        for sock in socks:
            try:
                fd = sock.fileno()
            except OSError:
                continue
            if fd >= 0:
                by_fd[fd] = sock
                poller.register(fd, select.POLLIN)
        try:
            events = poller.poll(max(timeout_s, 0.0) * 1000.0)
        except OSError:
            events = []
        # clients are read before newcomers are taken: a GCS whose first heartbeat is waiting becomes a
        # talker before a flood of connections in the same round could push it out
        ready = sorted((by_fd[fd] for fd, _ in events if fd in by_fd), key=lambda s: s in self._listeners)
        self._round += 1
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
        self._drop_idle()
        self._trim_silent()
        self._reap()
        return out

    def _accept(self, listener: socket.socket) -> None:
        """Take every connection waiting (a flood must not fill the backlog and bar the GCS)."""
        for _ in range(256):
            try:
                conn, _addr = listener.accept()
            except OSError:
                return
            self._take(conn)

    def _take(self, conn: socket.socket) -> None:
        conn.setblocking(False)
        conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        silent = [p for p in self.peers if p.kind == "tcp" and p.alive and not p.talked]
        if len(silent) >= self.silent_slots:
            # the oldest idle connection that had a round to speak in makes room; none (a burst): the
            # newcomer is held over the slots until the next round trims them (:meth:`_trim_silent`),
            # so neither a client of the burst nor the one after it is closed before it is read and
            # greeted; only beyond BURST_FACTOR times the slots is the newcomer closed
            heard = [p for p in silent if p.extra.get("round", 0) < self._round]
            if heard:
                self.stats.tcp_dropped += 1
                min(heard, key=lambda p: p.since).alive = False
                self._reap()
            elif len(silent) >= BURST_FACTOR * self.silent_slots:
                self.stats.tcp_dropped += 1
                conn.close()
                return
        peer = Peer(self, "tcp", conn)
        peer.extra["round"] = self._round
        self.peers.append(peer)
        self.connected = True

    def _trim_silent(self) -> None:
        """Close the oldest silent connections held over the slots that had a round to speak in."""
        silent = [p for p in self.peers if p.kind == "tcp" and p.alive and not p.talked]
        heard = sorted((p for p in silent if p.extra.get("round", 0) < self._round), key=lambda p: p.since)
        for p in heard[:max(0, len(silent) - self.silent_slots)]:
            p.alive = False
            self.stats.tcp_dropped += 1

    def _promote(self, peer: Peer) -> None:
        """``peer`` sent its first MAVLink packet: a talker now; the stalest talker goes if too many."""
        peer.talked = True
        if peer.kind != "tcp":
            return
        talkers = [p for p in self.peers if p.kind == "tcp" and p.alive and p.talked and p is not peer]
        if len(talkers) >= self.max_clients:
            min(talkers, key=lambda p: p.last_rx).alive = False
            self.stats.tcp_dropped += 1

    def _drop_idle(self) -> None:
        """Drop TCP clients that sent nothing for :attr:`idle_s` wall seconds."""
        limit = time.monotonic() - self.idle_s
        for p in self.peers:
            if p.kind == "tcp" and p.alive and p.last_rx < limit:
                p.alive = False
                self.stats.tcp_dropped += 1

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
        peer.last_rx = time.monotonic()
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
            if not peer.talked:
                self._promote(peer)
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
