"""The OPC UA address space of the virtual controller: names shared by server and client.

The companion specification OPC 40502 (OPC UA for CNC Systems) is loaded into the server
(:mod:`wingalign.execute.cnc_model`), and the controller is an instance of its types: the
object ``CncInterface`` (ours by name, a ``CncInterfaceType``) holds the spec's
``CncAxisList`` (a ``CncAxisListType``, browse name in the CNC namespace) with one
``CncAxisType`` object per axis (``P1.x``, ``P1.y``, ... in our namespace). Of an axis,
the spec's variables (browse names in the CNC namespace, :data:`AXIS_PATHS`):
``PosDirect/ActPos``, ``PosDirect/CmdPos``, ``PosDirect/RemDist`` (machine coordinates;
``PosIndirect``'s are NaN: no work offsets, ``ZeroOffset`` 0), ``ActTorque`` (CncDriveType)
and ``ActStatus`` (CncAxisStatus: 0 InPosition, 1 Moving, 2 Parked). Every value carries
``EngineeringUnits`` (UNECE codes) and ``EURange`` (a position's is the axis's stroke).

Ours (no name in OPC 40502, our namespace): the axis variables ``ActSpeed`` (m/s; the spec
has it on spindles) and ``FollowingError`` (m); on ``CncInterface`` the variables ``State``,
``StopReason``, ``Heartbeat`` (written by the client), ``ControllerTime``, ``Completed``,
``StoppedAt``, ``MinCupMargin``, ``ProgramHash``, ``ProgramSamples``, ``MaxSamples``,
``WatchdogTime``, ``Speed``, ``ServoPeriod``, ``FeedbackCount``, ``LastError``, and the
methods ``LoadProgram``, ``Start``, ``Stop``, ``Reset``, ``ReadFeedback``.

Units are SI (m, m/s, N m, s, N) throughout, but for the axis values of the address space:
mm, mm/s and N m there (:data:`AXIS_UNITS`, as each value's ``EngineeringUnits`` says),
the units of a CNC's clients; ``ReadFeedback`` and the method arguments stay SI.
"""
from __future__ import annotations

import numpy as np

__all__ = ["NAMESPACE", "CNC_NAMESPACE", "INTERFACE", "AXIS_LIST", "AXIS_VARIABLES", "AXIS_PATHS", "AXIS_UNITS", "INTERFACE_VARIABLES", "METHODS", "SETPOINT_FIELDS",
           "FEEDBACK_PER_AXIS", "STATE_CODES", "AXIS_STATUS", "pack_setpoints", "unpack_setpoints", "pack_feedback", "unpack_feedback",
           "MAX_FEEDBACK_PER_READ"]

NAMESPACE = "urn:wingalign:virtual-controller"
#: the namespace of OPC 40502
CNC_NAMESPACE = "http://opcfoundation.org/UA/CNC"
#: ours (the instance's name)
INTERFACE = "CncInterface"
#: the spec's (CNC namespace), a mandatory member of CncInterfaceType
AXIS_LIST = "CncAxisList"
#: per axis: name -> (OPC UA type name, from OPC 40502?)
AXIS_VARIABLES = {
    "ActPos": ("Double", True),
    "CmdPos": ("Double", True),
    "RemDist": ("Double", True),
    "ActTorque": ("Double", True),
    "ActStatus": ("Int32", True),
    "ActSpeed": ("Double", False),
    "FollowingError": ("Double", False),
}
#: per axis: name -> its browse path from the axis object, ((namespace, browse name), ...),
#: namespace "cnc" (OPC 40502) or "ours" (:data:`NAMESPACE`)
AXIS_PATHS = {
    "ActPos": (("cnc", "PosDirect"), ("cnc", "ActPos")),
    "CmdPos": (("cnc", "PosDirect"), ("cnc", "CmdPos")),
    "RemDist": (("cnc", "PosDirect"), ("cnc", "RemDist")),
    "ActTorque": (("cnc", "ActTorque"),),
    "ActStatus": (("cnc", "ActStatus"),),
    "ActSpeed": (("ours", "ActSpeed"),),
    "FollowingError": (("ours", "FollowingError"),),
}
#: per axis variable: its unit on the wire (a key of wingalign.execute.cnc_model.UNECE), None for
#: a status; inside, SI (the server multiplies by cnc_model.per_si, the client divides)
AXIS_UNITS = {"ActPos": "mm", "CmdPos": "mm", "RemDist": "mm", "ActTorque": "N m", "ActStatus": None, "ActSpeed": "mm/s",
              "FollowingError": "mm"}
#: on CncInterface (all ours): name -> OPC UA type name
INTERFACE_VARIABLES = {
    "State": "String",
    "StopReason": "String",
    "Heartbeat": "UInt32",
    "ControllerTime": "Double",
    "Completed": "Boolean",
    "StoppedAt": "Double",
    "MinCupMargin": "Double",
    "ProgramHash": "String",
    "ProgramSamples": "UInt32",
    "MaxSamples": "UInt32",
    "WatchdogTime": "Double",
    "Speed": "Double",
    "ServoPeriod": "Double",
    "FeedbackCount": "UInt32",
    "LastError": "String",
}
METHODS = ("LoadProgram", "Start", "KeepAlive", "Stop", "Reset", "ReadFeedback")
#: CncAxisStatus of OPC 40502
AXIS_STATUS = {"InPosition": 0, "Moving": 1, "Parked": 2}
#: the controller's states as numbers in the feedback table
STATE_CODES = ("idle", "running", "stopping", "stopped", "fault")
#: LoadProgram's Setpoints (ByteString of float64): per sample and axis these five numbers, sample-major
SETPOINT_FIELDS = ("position", "velocity", "acceleration", "torque", "friction_torque")
#: ReadFeedback's Data: per sample t, then these per axis (3N each), then the state code
FEEDBACK_PER_AXIS = ("act_pos", "cmd_pos", "following_error", "act_torque", "act_speed")
#: samples returned by one ReadFeedback call at most
MAX_FEEDBACK_PER_READ = 1000


def pack_setpoints(program) -> bytes:
    """The program's set-points as LoadProgram's ByteString: float64 little-endian,
    (T, 3N, 5) sample-major (a ByteString, not a Double[]: 7 MB of doubles for the
    paper's 20 s move encode ~100 times faster)."""
    a = np.stack([getattr(program, f) for f in SETPOINT_FIELDS], axis=-1)
    return np.ascontiguousarray(a, dtype="<f8").tobytes()


def unpack_setpoints(data: bytes, n_axes: int) -> dict:
    """Inverse of :func:`pack_setpoints`: {field: (T, 3N) array}; ValueError if the length does not fit."""
    if len(data or b"") % 8:
        raise ValueError(f"Setpoints has {len(data)} bytes, not a whole number of float64")
    a = np.frombuffer(data or b"", dtype="<f8")
    per = n_axes * len(SETPOINT_FIELDS)
    if a.size == 0 or a.size % per:
        raise ValueError(f"Setpoints has {a.size} numbers, not a whole number of samples of {n_axes} axes x {len(SETPOINT_FIELDS)} fields")
    a = a.reshape(-1, n_axes, len(SETPOINT_FIELDS))
    return {f: a[..., k] for k, f in enumerate(SETPOINT_FIELDS)}


def pack_feedback(samples) -> list[float]:
    """Feedback samples (dicts of the controller) as ReadFeedback's flat Double array."""
    rows = []
    for s in samples:
        rows.append(np.concatenate([[s["t"]], *[np.asarray(s[k], dtype=float) for k in FEEDBACK_PER_AXIS], [STATE_CODES.index(s["state"])]]))
    return np.concatenate(rows).tolist() if rows else []


def unpack_feedback(flat, n_axes: int) -> list[dict]:
    """Inverse of :func:`pack_feedback`."""
    a = np.asarray(flat, dtype=float)
    width = 2 + n_axes * len(FEEDBACK_PER_AXIS)
    if a.size % width:
        raise ValueError(f"feedback of {a.size} numbers is not a whole number of rows of {width}")
    out = []
    for row in a.reshape(-1, width):
        s = {"t": float(row[0]), "state": STATE_CODES[int(row[-1])]}
        for k, f in enumerate(FEEDBACK_PER_AXIS):
            s[f] = row[1 + k * n_axes : 1 + (k + 1) * n_axes].copy()
        out.append(s)
    return out
