"""OPC 40502 (OPC UA for CNC Systems) in the virtual controller's address space.

The companion specification's NodeSet is bundled (``wingalign/data/nodesets``, with its
licence and attribution in NOTICE.md) and loaded into the server with asyncua's
``import_xml``: the controller's objects are then instances of the spec's types
(``CncInterfaceType``, ``CncAxisListType``, ``CncAxisType``), and a client of another
OPC UA stack sees what a CNC is.

:func:`nodeset_xml` is the NodeSet as loaded: the bundled file unchanged but for its
example instances that have no parent in the file (``Axes``, ``X``, ``Channel_1``... of
the 2017 NodeSet, with their children), which a server cannot place and which describe
no machine of ours; every type, data type and type member is kept.

Units: on the wire an axis value is in the unit a CNC client expects (mm, mm/s, N m:
:data:`wingalign.execute.opcua_names.AXIS_UNITS`), declared by ``EngineeringUnits``
(EUInformation with the UNECE common code of the unit, :data:`UNECE`) and bounded by
``EURange`` (an axis position's range is its stroke from the cell file); SI inside, the
factor from :func:`wingalign.model.units.to_si` (:func:`per_si`), applied by the server
when it writes and the client when it reads.
"""
from __future__ import annotations

import functools
import xml.etree.ElementTree as ET
from importlib import resources
from pathlib import Path

__all__ = ["CNC_URI", "NODESET", "TYPES", "UNECE", "UNITS_URI", "nodeset_xml", "unit_id", "eu_information", "eu_range",
           "load", "describe", "per_si"]

#: the namespace of OPC 40502
CNC_URI = "http://opcfoundation.org/UA/CNC"
#: the bundled NodeSet file (inside the package)
NODESET = "Opc.Ua.CNC.NodeSet.xml"
#: the object types we instantiate: browse name -> numeric id in the CNC namespace
TYPES = {"CncInterfaceType": 1007, "CncAxisListType": 1008, "CncAxisType": 1004}
#: the namespace of UNECE units in EUInformation (OPC 10000-8)
UNITS_URI = "http://www.opcfoundation.org/UA/units/un/cefact"
#: the units on the wire: symbol -> (UNECE common code, description, kind of wingalign.model.units)
UNECE = {"mm": ("MMT", "millimetre", "length"), "mm/s": ("C16", "millimetre per second", "speed"),
         "N m": ("NU", "newton metre", "torque")}

_UA = "{http://opcfoundation.org/UA/2011/03/UANodeSet.xsd}"
#: hierarchical references (a parent holds its child by one of these)
_HIERARCHICAL = {"HasComponent", "HasProperty", "Organizes", "HasOrderedComponent", "HasSubtype", "HasChild",
                 "Aggregates", "HasEventSource", "HasNotifier",
                 "i=47", "i=46", "i=35", "i=49", "i=45", "i=34", "i=44", "i=36", "i=48"}


def unit_id(code: str) -> int:
    """The UnitId of a UNECE common code (OPC 10000-8: its characters' bytes, big-endian;
    "MTR" -> 5067858)."""
    if not 1 <= len(code) <= 3:
        raise ValueError(f"UNECE common code {code!r}: 1 to 3 characters")
    out = 0
    for ch in code:
        out = (out << 8) | ord(ch)
    return out


def per_si(symbol: str | None) -> float:
    """Units ``symbol`` (a key of :data:`UNECE`; None: a plain number) per SI unit (mm: 1000)."""
    if symbol is None:
        return 1.0
    from wingalign.model.units import to_si

    return 1.0 / to_si(f"1 {symbol}", UNECE[symbol][2])


def eu_information(symbol: str):
    """The asyncua EUInformation of our unit ``symbol`` (a key of :data:`UNECE`)."""
    from asyncua import ua

    code, description, _ = UNECE[symbol]
    return ua.EUInformation(NamespaceUri=UNITS_URI, UnitId=unit_id(code), DisplayName=ua.LocalizedText(symbol),
                            Description=ua.LocalizedText(description))


def eu_range(low: float, high: float):
    """The asyncua Range (low, high) in the value's unit."""
    from asyncua import ua

    return ua.Range(Low=float(low), High=float(high))


@functools.lru_cache(maxsize=1)
def nodeset_xml() -> str:
    """The bundled NodeSet as loaded (see the module's docstring): its nodes placed in the
    address space, the parentless example instances left out."""
    text = (resources.files("wingalign") / "data" / "nodesets" / NODESET).read_text(encoding="utf-8")
    ET.register_namespace("", _UA[1:-1])
    for p, uri in (("xsi", "http://www.w3.org/2001/XMLSchema-instance"), ("xsd", "http://www.w3.org/2001/XMLSchema")):
        ET.register_namespace(p, uri)
    root = ET.fromstring(text)
    nodes = {n.get("NodeId"): n for n in root if n.get("NodeId")}
    parents: dict[str, set] = {nid: set() for nid in nodes}
    for nid, n in nodes.items():
        if n.get("ParentNodeId"):
            parents[nid].add(n.get("ParentNodeId"))
        for ref in n.iter(_UA + "Reference"):
            if ref.get("ReferenceType") not in _HIERARCHICAL:
                continue
            other = (ref.text or "").strip()
            if ref.get("IsForward", "true") == "false":
                parents[nid].add(other)
            elif other in parents:
                parents[other].add(nid)
    placed = set()
    changed = True
    while changed:  # a node is placed when a parent is in the base namespace (ns=0) or placed
        changed = False
        for nid, ps in parents.items():
            if nid not in placed and any(not p.startswith("ns=") or p in placed for p in ps):
                placed.add(nid)
                changed = True
    dropped = set(nodes) - placed
    for nid in dropped:
        root.remove(nodes[nid])
    for nid in placed:  # and the references of the kept nodes to them
        for refs in nodes[nid].iter(_UA + "References"):
            for ref in list(refs):
                if (ref.text or "").strip() in dropped:
                    refs.remove(ref)
    return ET.tostring(root, encoding="unicode")


@functools.lru_cache(maxsize=1)
def _source() -> str:
    """What the NodeSet as loaded is made of: the bundled file and this module (its
    filter): the kept import's key, without filtering the XML again."""
    nodeset = (resources.files("wingalign") / "data" / "nodesets" / NODESET).read_text(encoding="utf-8")
    return nodeset + "\0" + Path(__file__).read_text(encoding="utf-8")


async def load(srv, *, cache: bool = True) -> int:
    """Load the NodeSet into asyncua server ``srv``; the CNC namespace's index. Raises
    RuntimeError if a type we instantiate is missing after the load.

    asyncua's ``import_xml`` takes 1 to 2 s (its address-space bookkeeping, node by node,
    not the XML): its result is kept (:mod:`wingalign.execute.nodeset_cache`, in this
    process and in the user's cache folder) and put in place again at the next start of a
    server in the same state, in milliseconds. cache=False: ``import_xml`` always."""
    from asyncua import ua

    from wingalign.execute import nodeset_cache

    if not (cache and await nodeset_cache.replay(srv, _source())):
        mark = nodeset_cache.mark(srv) if cache else None
        await srv.import_xml(xmlstring=nodeset_xml())
        if mark is not None:
            await nodeset_cache.remember(srv, _source(), mark)
    cnc = await srv.get_namespace_index(CNC_URI)
    for name, i in TYPES.items():
        bn = await srv.get_node(ua.NodeId(i, cnc)).read_browse_name()
        if bn.Name != name:
            raise RuntimeError(f"{NODESET}: ns={cnc};i={i} is {bn.Name!r}, not {name}")
    return cnc


async def describe(node, unit: str | None, low: float, high: float, *, ns: int = 0) -> None:
    """Give variable ``node`` its ``EngineeringUnits`` (``unit``, a key of :data:`UNECE`)
    and ``EURange`` (low, high; NaN where unknown): the properties of that name under it
    (browse names in namespace ``ns``; 0, OPC UA's own, for a variable that does not have
    them from its type) are written, or added when missing. low, high: in ``unit``."""
    from asyncua import ua

    async def put(name: str, value, datatype: int):
        variant = ua.Variant(value, ua.VariantType.ExtensionObject)
        try:
            prop = await node.get_child([ua.QualifiedName(name, ns)])
        except ua.UaError:
            await node.add_property(ua.NodeId(0, node.nodeid.NamespaceIndex), ua.QualifiedName(name, ns), variant,
                                    datatype=ua.NodeId(datatype))
            return
        await prop.write_value(variant)

    if unit is not None:
        await put("EngineeringUnits", eu_information(unit), 887)  # i=887 EUInformation
    await put("EURange", eu_range(low, high), 884)  # i=884 Range
