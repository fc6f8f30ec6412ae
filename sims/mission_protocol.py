"""The MAVLink mission protocol, both ways, with ArduPilot's guided-waypoint shortcut.

Uploads: MISSION_COUNT is answered with MISSION_REQUEST (or MISSION_REQUEST_INT once the peer has
sent a MISSION_ITEM_INT, as ArduPilot does), item by item, re-requested after 1 s up to 5 times,
then MISSION_ACK. Downloads: MISSION_REQUEST_LIST -> MISSION_COUNT, MISSION_REQUEST(_INT) -> item.
A MISSION_ITEM(_INT) with ``current = 2`` is a guided-mode waypoint, handed to ``guided_target``.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from pymavlink.dialects.v20 import ardupilotmega as mavlink

from sims.links import Peer


@dataclass
class _Upload:
    """A mission upload in progress on one peer."""

    peer: Peer
    count: int
    mission_type: int
    items: list[Any]
    next_seq: int = 0
    last_request: float = 0.0
    tries: int = 0


GuidedTarget = Callable[[str, float, float, int, float], bool]
"""``guided_target(kind, lat, lon, frame, alt) -> accepted``."""


class MissionServer:
    """Stored missions (plan, fence, rally) and the upload in progress."""

    def __init__(self, guided_target: GuidedTarget, count: Callable[[str], None]) -> None:
        self.mission: dict[int, list[Any]] = {0: [], 1: [], 2: []}
        self.guided_target = guided_target
        self.count = count
        self._upload: _Upload | None = None

    def on_count(self, peer: Peer, m: Any) -> None:
        """MISSION_COUNT: start an upload."""
        mtype = getattr(m, "mission_type", 0)
        if mtype not in self.mission:
            peer.send(mavlink.MAVLink_mission_ack_message(m.get_srcSystem(), m.get_srcComponent(),
                                                          mavlink.MAV_MISSION_UNSUPPORTED, mtype))
            return
        self._upload = _Upload(peer, int(m.count), mtype, [])
        if m.count == 0:
            self._finish_upload()
        else:
            self._request_item(time.monotonic())

    def _request_item(self, now: float) -> None:
        up = self._upload
        assert up is not None
        cls = mavlink.MAVLink_mission_request_int_message if up.peer.mission_int \
            else mavlink.MAVLink_mission_request_message
        up.peer.send(cls(up.peer.extra.get("sys", 255), up.peer.extra.get("comp", 0), up.next_seq,
                         up.mission_type))
        up.last_request, up.tries = now, up.tries + 1

    def on_item(self, peer: Peer, m: Any) -> None:
        """MISSION_ITEM(_INT): the next item of an upload, or a guided waypoint."""
        if m.get_type() == "MISSION_ITEM_INT":
            peer.mission_int = True
        peer.extra.update(sys=m.get_srcSystem(), comp=m.get_srcComponent())
        if m.current == 2:  # ArduPilot: a guided-mode waypoint
            scale = 1e7 if m.get_type() == "MISSION_ITEM_INT" else 1.0
            ok = self.guided_target("MISSION_ITEM_GUIDED", m.x / scale, m.y / scale, m.frame, m.z)
            peer.send(mavlink.MAVLink_mission_ack_message(
                m.get_srcSystem(), m.get_srcComponent(),
                mavlink.MAV_MISSION_ACCEPTED if ok else mavlink.MAV_MISSION_ERROR, 0))
            return
        up = self._upload
        if up is None or up.peer is not peer or getattr(m, "mission_type", 0) != up.mission_type:
            self.count("mission_item_unexpected")
            return
        if m.seq != up.next_seq:
            self._request_item(time.monotonic())
            return
        up.items.append(m)
        up.next_seq += 1
        up.tries = 0
        if up.next_seq >= up.count:
            self._finish_upload()
        else:
            self._request_item(time.monotonic())

    def _finish_upload(self) -> None:
        up = self._upload
        assert up is not None
        self.mission[up.mission_type] = up.items
        up.peer.send(mavlink.MAVLink_mission_ack_message(up.peer.extra.get("sys", 255),
                                                         up.peer.extra.get("comp", 0),
                                                         mavlink.MAV_MISSION_ACCEPTED, up.mission_type))
        self._upload = None

    def timeouts(self, now: float) -> None:
        """Re-request a missing item after 1 s; give up after 5 tries or when the peer is gone."""
        up = self._upload
        if up is None or now - up.last_request < 1.0:
            return
        if up.tries >= 5 or not up.peer.alive:
            self.count("mission_upload_timeout")
            self._upload = None
            return
        self._request_item(now)

    def on_request_list(self, peer: Peer, m: Any) -> None:
        """MISSION_REQUEST_LIST: how many items are stored."""
        mtype = getattr(m, "mission_type", 0)
        items = self.mission.get(mtype, [])
        peer.send(mavlink.MAVLink_mission_count_message(m.get_srcSystem(), m.get_srcComponent(),
                                                        len(items), mtype))

    def on_request(self, peer: Peer, m: Any) -> None:
        """MISSION_REQUEST(_INT): one stored item, in the form asked for."""
        mtype = getattr(m, "mission_type", 0)
        items = self.mission.get(mtype, [])
        if not 0 <= m.seq < len(items):
            peer.send(mavlink.MAVLink_mission_ack_message(m.get_srcSystem(), m.get_srcComponent(),
                                                          mavlink.MAV_MISSION_INVALID_SEQUENCE, mtype))
            return
        it = items[m.seq]
        is_int = it.get_type() == "MISSION_ITEM_INT"
        x, y = (it.x / 1e7, it.y / 1e7) if is_int else (it.x, it.y)
        args = (m.get_srcSystem(), m.get_srcComponent(), m.seq, it.frame, it.command, 0,
                it.autocontinue, it.param1, it.param2, it.param3, it.param4)
        if m.get_type() == "MISSION_REQUEST_INT":
            out = mavlink.MAVLink_mission_item_int_message(*args, int(round(x * 1e7)), int(round(y * 1e7)),
                                                           it.z, mtype)
        else:
            out = mavlink.MAVLink_mission_item_message(*args, x, y, it.z, mtype)
        peer.send(out)

    def on_clear(self, peer: Peer, m: Any) -> None:
        """MISSION_CLEAR_ALL."""
        mtype = getattr(m, "mission_type", 0)
        self.mission[mtype if mtype in self.mission else 0] = []
        peer.send(mavlink.MAVLink_mission_ack_message(m.get_srcSystem(), m.get_srcComponent(),
                                                      mavlink.MAV_MISSION_ACCEPTED, mtype))
