"""The phasebal wire protocol, ground side (definition: protocol/phasebal.xml).

``decode``/``check`` parse one MAVLink v1 frame with the same reason codes as
the drone's C decoder (``pbWireDecode``); ``encode``/``Sender`` build frames;
``config_packets`` splits a :class:`MissionConfig` into the six configuration
parts plus the CRC-32 commit. Message classes come from the generated module
:mod:`phasebal.protocol.generated.phasebal` (``python protocol/generate.py``).
"""

from .wire import (
    AGENT_FLAG_MASK,
    APPCHANNEL_MTU,
    COMPONENT_ID,
    CONFIG_PARTS,
    GROUND_SYSTEM_ID,
    MESSAGES,
    OVERHEAD,
    P2P_MTU,
    PROTOCOL_VERSION,
    AgentFlag,
    Command,
    CurveKind,
    HeadingMode,
    MissionConfig,
    Packet,
    Reason,
    Result,
    Role,
    Sender,
    State,
    VersionMismatchError,
    WireError,
    check,
    check_hello_reply,
    config_crc,
    config_packets,
    config_parts,
    decode,
    encode,
    frame_size,
)

__all__ = [
    "AGENT_FLAG_MASK",
    "APPCHANNEL_MTU",
    "COMPONENT_ID",
    "CONFIG_PARTS",
    "GROUND_SYSTEM_ID",
    "MESSAGES",
    "OVERHEAD",
    "P2P_MTU",
    "PROTOCOL_VERSION",
    "AgentFlag",
    "Command",
    "CurveKind",
    "HeadingMode",
    "MissionConfig",
    "Packet",
    "Reason",
    "Result",
    "Role",
    "Sender",
    "State",
    "VersionMismatchError",
    "WireError",
    "check",
    "check_hello_reply",
    "config_crc",
    "config_packets",
    "config_parts",
    "decode",
    "encode",
    "frame_size",
]
