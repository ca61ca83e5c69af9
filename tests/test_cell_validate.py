"""Cell.validate: a cell built through the API passes the checks a cell file passes.

``replace`` and ``with_move`` return checked copies; what the file loader refuses, they
refuse too, naming the key and the (SI) value. The hardware stands apart from the move.
"""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from wingalign.model.cell import Cell, CellError, Hardware, load_cell


@pytest.fixture(scope="module")
def paper():
    return load_cell(None)


@pytest.mark.parametrize("changes, key, why", [
    ({"mass": 0.0}, "wing.mass = 0.0", "positive"),
    ({"lead": np.full((3, 3), 0.005) * [[1, 1, 1], [1, 0, 1], [1, 1, 1]]}, "positioner[1] (P2).lead[1] = 0.0", "positive"),
    ({"inertia": np.diag([100.0, 100.0, 830.0])}, "wing.inertia", "triangle inequality"),
    ({"attach": np.array([[0.0, 0.0, 0.0], [0.1, 0.2, -0.05], [0.2, 0.4, -0.1]])}, "positioner[*].attach", "collinear"),
    ({"names": ("P1", "P1", "P3")}, "positioner[1] (P1).name = 'P1'", "the same name as positioner[0] (P1) ignoring case"),
    ({"names": ("P1", "p1", "P3")}, "positioner[1] (p1).name = 'p1'", "the same name as positioner[0] (P1) ignoring case"),
    ({"names": ("P1", "P_2", "P3")}, "positioner[1].name = 'P_2'", "a letter followed by letters, digits or '-'"),
    ({"names": ("P1", "[/x]", "P3")}, "positioner[1].name = '[/x]'", "a letter followed by letters, digits or '-'"),
    ({"friction": np.full((3, 3), -0.1)}, "positioner[0] (P1).friction[0] = -0.1", ">= 0"),
    ({"base_origin": np.full((3, 3), np.nan)}, "positioner[0] (P1).base.origin[0] = nan", "not finite"),
])
def test_replace_refuses_what_the_loader_refuses(paper, changes, key, why):
    with pytest.raises(CellError) as info:
        paper.replace(**changes)
    msg = str(info.value)
    assert key in msg and why in msg and msg.startswith(paper.source), msg


def test_replace_checks_limits_cups_and_servo(paper):
    lim = dataclasses.replace(paper.limits, max_force=np.full((3, 3), -1.0))
    with pytest.raises(CellError, match=r"positioner\[0\] \(P1\)\.max_force\[0\] = -1\.0 \(SI\): a limit must be positive"):
        paper.replace(limits=lim)
    cont = dataclasses.replace(paper.contact, present=np.ones(3, bool), safety_factor=np.array([2.0, 0.5, 2.0]),
                               vacuum_hold=np.zeros(3), normal=np.tile([0.0, 0.0, 1.0], (3, 1)))
    with pytest.raises(CellError, match=r"positioner\[1\] \(P2\)\.contact\.safety_factor = 0\.5"):
        paper.replace(contact=cont)
    with pytest.raises(CellError, match=r"servo\.period = 0\.0"):
        paper.replace(servo=dataclasses.replace(paper.servo, period=0.0))


@pytest.mark.parametrize("changes, key", [
    ({"duration": 0.0}, "move.duration = 0.0"),
    ({"rate": -5.0}, "move.rate = -5.0"),
    ({"path": "straight"}, "move.path = 'straight'"),
    ({"target": [0, 0, 0, np.nan, 0, 0]}, "move.to"),
    ({"start": [0, 0, 0]}, "move.from"),
])
def test_with_move_refuses_a_bad_move(paper, changes, key):
    with pytest.raises(CellError, match=key.replace("(", r"\(").replace(".", r"\.")):
        paper.with_move(**changes)


def test_a_valid_change_passes_and_stays_read_only(paper):
    c = paper.replace(masses=np.zeros((3, 3)))  # massless carriages: an analytic case, allowed
    assert not c.masses.flags.writeable and (c.masses == 0).all()
    m = paper.with_move(start=[0.0, 0.0, 0.001, 0.0, 0.0, 0.0], duration=5.0)
    assert not m.move.start.flags.writeable and m.move.duration == 5.0 and m.move.target is paper.move.target


def test_hardware_apart_from_the_move(paper):
    hw = paper.hardware
    assert type(hw) is Hardware and not hasattr(hw, "move")
    assert isinstance(paper, Hardware)
    again = Cell.of(hw, paper.move)
    assert again == paper
    with pytest.raises(CellError, match="move.duration"):
        Cell.of(hw, dataclasses.replace(paper.move, duration=-1.0))
