"""The OPC 40502 NodeSet put in place from the kept import (wingalign.execute.nodeset_cache)
gives the very address space asyncua's import_xml makes: every node, reference,
attribute value and namespace; and a kept file that is not ours is not loaded."""
from __future__ import annotations

import asyncio
import os

import pytest

from wingalign.execute import cnc_model, nodeset_cache


def _state(srv) -> dict:
    """Every node: its references and its attributes' values (timestamps left out)."""
    out = {}
    for nid, nd in nodeset_cache._aspace(srv)._nodes.items():
        refs = sorted(repr(r) for r in nd.references)
        attrs = {a: repr(v.value.Value if v.value is not None else None) for a, v in nd.attributes.items()}
        out[nid.to_string()] = (refs, attrs)
    return out


def _diff(a: dict, b: dict) -> set:
    return {k for k in a.keys() | b.keys() if a.get(k) != b.get(k)}


async def _server(load: bool, **kw):
    from asyncua import Server

    srv = Server()
    await srv.init()
    before = _state(srv)
    if load:
        await cnc_model.load(srv, **kw)
    return srv, before


def test_a_replayed_import_is_the_imported_address_space(tmp_path, monkeypatch):
    monkeypatch.setenv("WINGALIGN_CACHE", str(tmp_path))
    monkeypatch.setattr(nodeset_cache, "_KEPT", {})

    async def main():
        imported, before_a = await _server(True, cache=False)
        remembered, _ = await _server(True)  # imports, keeps the difference (this process and the file)
        files = list(tmp_path.glob("nodeset-*.pickle"))
        assert len(files) == 1 and (files[0].stat().st_mode & 0o777) == 0o600
        nodeset_cache._KEPT.clear()  # as a new process: from the file
        replayed, before_c = await _server(False)
        assert await nodeset_cache.replay(replayed, cnc_model._source())
        cnc = await replayed.get_namespace_index(cnc_model.CNC_URI)
        for name, i in cnc_model.TYPES.items():  # the types we instantiate are there
            assert (await replayed.get_node(f"ns={cnc};i={i}").read_browse_name()).Name == name
        a, b, c = _state(imported), _state(remembered), _state(replayed)
        assert len(a) > len(before_a) + 400  # the NodeSet's nodes are in
        noise = _diff(before_a, before_c)  # what differs between two fresh servers (their start time)
        assert _diff(a, c) <= noise and _diff(a, b) <= noise, sorted(_diff(a, c) - noise)[:10]
        assert await imported.get_namespace_array() == await replayed.get_namespace_array()

    asyncio.run(main())


def test_a_kept_file_writable_by_others_is_not_loaded(tmp_path, monkeypatch):
    monkeypatch.setenv("WINGALIGN_CACHE", str(tmp_path))
    monkeypatch.setattr(nodeset_cache, "_KEPT", {})

    async def main():
        await _server(True)
        (f,) = tmp_path.glob("nodeset-*.pickle")
        os.chmod(f, 0o666)
        nodeset_cache._KEPT.clear()
        srv, _ = await _server(False)
        assert not await nodeset_cache.replay(srv, cnc_model._source())
        f.write_bytes(b"torn")
        os.chmod(f, 0o600)
        assert not await nodeset_cache.replay(srv, cnc_model._source())  # not a pickle: import instead
        await cnc_model.load(srv)  # and the import works after the refusals
        assert (await srv.get_node(f"ns={await srv.get_namespace_index(cnc_model.CNC_URI)};i=1004").read_browse_name()).Name == "CncAxisType"

    asyncio.run(main())
