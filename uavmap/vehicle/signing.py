"""MAVLink2 signing keys, shared by the executor's vehicle and uavmap's simulator."""

from __future__ import annotations

import hashlib


def signing_key_bytes(key: str | bytes) -> bytes:
    """The 32-byte MAVLink2 secret key for a passphrase, like MAVProxy's ``signing setup KEY``.

    A 64-character hex string is the key itself; any other string is hashed with SHA-256.
    """
    if isinstance(key, bytes):
        return key if len(key) == 32 else hashlib.sha256(key).digest()
    text = key.strip()
    if len(text) == 64:
        try:
            return bytes.fromhex(text)
        except ValueError:
            pass
    return hashlib.sha256(text.encode()).digest()
