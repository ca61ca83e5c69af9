"""The OPC 40502 NodeSet's import into an asyncua server, kept and put in place again.

asyncua's ``import_xml`` spends its 1 to 2 s adding the NodeSet's ~500 nodes one by one
through the server's node management (browsing for parents and reverse references each
time). What it leaves behind is plain data of the server's address space: the new nodes
(``AddressSpace._nodes``), the references it added to nodes that were there already
(the base types' ``HasSubtype``, the ``Namespaces`` object's children), the namespace
URIs it registered and the node id counters. :func:`remember` takes that difference
after an import; :func:`replay` puts it into a server in the same state before the
import (the same namespace array, the same nodes), a fresh copy each time, in
milliseconds. The difference is kept in this process and written (pickled) to the
user's cache folder (``$WINGALIGN_CACHE``, else ``$XDG_CACHE_HOME/wingalign``, else
``~/.cache/wingalign``; mode 0600, read back only when owned by this user and writable by
no one else), under a key of everything it depends on: asyncua's and Python's versions,
the NodeSet text and the module filtering it, the server's namespace array and node count before the import. Any
mismatch or error: ``replay`` answers False and the caller imports the XML.
tests/test_opcua_cnc_cache.py checks that a replayed address space equals an imported one.
"""
from __future__ import annotations

import dataclasses
import enum
import hashlib
import io
import os
import pickle
import sys
import tempfile
from pathlib import Path

__all__ = ["mark", "remember", "replay", "cache_folder"]

_KEPT: dict[str, bytes] = {}  # key -> pickled difference (this process)


class Later:
    """A value of a class asyncua made at run time from the NodeSet's DataTypeDefinitions
    (CncPositionDataType, the spec's enumerations): kept as its class name and fields,
    made again once the replayed server has made its classes (load_data_type_definitions)."""

    def __init__(self, name: str, state):
        self.name, self.state = name, state

    def make(self):
        from asyncua import ua

        cls = getattr(ua, self.name, None)
        if cls is None:
            raise RuntimeError(f"OPC 40502 NodeSet: the data type {self.name} was not made again from its definition")
        if isinstance(self.state, dict):
            return cls(**{k: _made(v) for k, v in self.state.items()})
        return cls(self.state)


def _made(v):
    if isinstance(v, Later):
        return v.make()
    if isinstance(v, list):
        return [_made(x) for x in v]
    return v


def _dynamic(cls) -> bool:
    """A class pickle cannot find by its module and name (made at run time)."""
    mod = sys.modules.get(cls.__module__)
    return getattr(mod, cls.__qualname__, None) is not cls


def _made_by_asyncua(cls) -> bool:
    """A class asyncua made from a DataTypeDefinition: in its module (asyncua 2), or, as
    asyncua 1.1 makes them (their ``__module__`` "builtins"), registered in ``asyncua.ua``."""
    from asyncua import ua

    return cls.__module__.startswith("asyncua") or getattr(ua, cls.__name__, None) is cls


class _Pickler(pickle.Pickler):
    def reducer_override(self, obj):
        cls = type(obj)
        if not isinstance(obj, type) and _dynamic(cls) and _made_by_asyncua(cls):
            if dataclasses.is_dataclass(obj):
                return Later, (cls.__name__, {f.name: getattr(obj, f.name) for f in dataclasses.fields(obj)})
            if isinstance(obj, enum.Enum):
                return Later, (cls.__name__, obj.value)
        return NotImplemented


def _resolve(nodes: dict) -> None:
    """The Later values of ``nodes`` made (in place of their DataValues)."""
    for nd in nodes.values():
        for av in nd.attributes.values():
            dv = av.value
            if dv is None or dv.Value is None:
                continue
            made = _made(dv.Value.Value)
            if made is not dv.Value.Value:
                av.value = dataclasses.replace(dv, Value=dataclasses.replace(dv.Value, Value=made))


def cache_folder() -> Path:
    """Where the differences are written (see the module text)."""
    if os.environ.get("WINGALIGN_CACHE"):
        return Path(os.environ["WINGALIGN_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "wingalign"


def _aspace(srv):
    return srv.iserver.aspace


def mark(srv) -> dict:
    """The address space before the import: each node's reference count, the node id
    counters, the namespace array."""
    from asyncua import ua

    nodes = _aspace(srv)._nodes
    ns = nodes[ua.NodeId(ua.ObjectIds.Server_NamespaceArray)].attributes[ua.AttributeIds.Value].value.Value.Value
    return {"refs": {nid: len(nd.references) for nid, nd in nodes.items()}, "namespaces": list(ns),
            "counter": dict(_aspace(srv)._nodeid_counter)}


def _key(xml: str, namespaces: list, count: int) -> str:
    import asyncua

    h = hashlib.sha256()
    for part in (getattr(asyncua, "__version__", "?"), sys.version, repr(namespaces), str(count), xml):
        h.update(part.encode("utf-8"))
        h.update(b"\0")
    return h.hexdigest()


async def remember(srv, xml: str, before: dict) -> None:
    """Keep what the import of ``xml`` added to ``srv`` since ``before`` (:func:`mark`)."""
    aspace = _aspace(srv)
    now = mark(srv)
    nodes = aspace._nodes
    diff = {"uris": now["namespaces"][len(before["namespaces"]):],
            "nodes": {nid: nd for nid, nd in nodes.items() if nid not in before["refs"]},
            "refs": {nid: nodes[nid].references[n:] for nid, n in before["refs"].items() if len(nodes[nid].references) > n},
            "counter": {k: v for k, v in now["counter"].items() if before["counter"].get(k) != v}}
    try:
        buf = io.BytesIO()
        _Pickler(buf, protocol=pickle.HIGHEST_PROTOCOL).dump(diff)
        blob = buf.getvalue()
        pickle.loads(blob)  # noqa: S301 - our own bytes: a difference that cannot be read back is not kept
    except Exception:  # noqa: BLE001 - something of the address space does not pickle: import every time
        return
    key = _key(xml, before["namespaces"], len(before["refs"]))
    _KEPT[key] = blob
    _write(key, blob)


def _write(key: str, blob: bytes) -> None:
    folder = cache_folder()
    try:
        folder.mkdir(mode=0o700, parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=".nodeset-")
        with os.fdopen(fd, "wb") as f:
            f.write(blob)
        os.replace(tmp, folder / f"nodeset-{key[:32]}.pickle")  # mkstemp made it 0600
    except OSError:  # a read-only home: kept in this process only
        pass


def _read(key: str) -> bytes | None:
    path = cache_folder() / f"nodeset-{key[:32]}.pickle"
    try:
        st = path.stat()
        if st.st_uid != os.getuid() or st.st_mode & 0o022:  # someone else's, or writable by others: not ours to load
            return None
        return path.read_bytes()
    except OSError:
        return None


async def replay(srv, xml: str) -> bool:
    """Put the kept import of ``xml`` into ``srv`` (True), or do nothing (False: no kept
    import for a server in this state, or it could not be read)."""
    before = mark(srv)
    key = _key(xml, before["namespaces"], len(before["refs"]))
    blob = _KEPT.get(key) or _read(key)
    if blob is None:
        return False
    try:
        diff = pickle.loads(blob)  # noqa: S301 - written by this user, mode 0600 (see _read)
    except Exception:  # noqa: BLE001 - a torn or foreign file: import the XML instead
        return False
    aspace = _aspace(srv)
    if any(nid in aspace._nodes for nid in diff["nodes"]) or any(nid not in aspace._nodes for nid in diff["refs"]):
        return False
    for i, uri in enumerate(diff["uris"]):
        if await srv.register_namespace(uri) != len(before["namespaces"]) + i:
            raise RuntimeError(f"OPC 40502 NodeSet: namespace {uri!r} registered at another index than at its import")
    aspace._nodes.update(diff["nodes"])
    for nid, refs in diff["refs"].items():
        aspace._nodes[nid].references.extend(refs)
    aspace._nodeid_counter.update(diff["counter"])
    await _make_classes(srv, diff["nodes"])  # the classes the import made, from the replayed definitions
    _resolve(diff["nodes"])
    _KEPT[key] = blob
    return True


async def _make_classes(srv, nodes: dict) -> None:
    """What asyncua's importer does for each DataType node it adds (its Python class of a
    structure, an enumeration or an option set, its alias of a base type), in the order
    the import added them (a type's parts before it)."""
    from types import SimpleNamespace

    from asyncua import ua
    from asyncua.common.structures104 import (load_basetype_alias_xml_import, load_custom_struct_xml_import,
                                              load_enum_xml_import)

    def attr(nd, a):
        av = nd.attributes.get(a)
        return None if av is None or av.value is None or av.value.Value is None else av.value.Value.Value

    for nid, nd in nodes.items():
        if attr(nd, ua.AttributeIds.NodeClass) != ua.NodeClass.DataType:
            continue
        parent = next((r.NodeId for r in nd.references if not r.IsForward and r.ReferenceTypeId == ua.NodeId(ua.ObjectIds.HasSubtype)), None)
        definition = attr(nd, ua.AttributeIds.DataTypeDefinition)
        attrs = SimpleNamespace(DisplayName=attr(nd, ua.AttributeIds.DisplayName), DataTypeDefinition=definition)
        if isinstance(definition, ua.StructureDefinition):
            await load_custom_struct_xml_import(nid, attrs)
        elif isinstance(definition, ua.EnumDefinition):
            await load_enum_xml_import(nid, attrs, parent != ua.NodeId(ua.ObjectIds.Enumeration))
        elif definition is None and parent is not None and parent != ua.NodeId(ua.ObjectIds.Structure):
            await load_basetype_alias_xml_import(srv, attr(nd, ua.AttributeIds.BrowseName).Name, nid, parent)
