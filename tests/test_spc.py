"""The individuals chart and the Western Electric rules (wingalign.metrology.spc),
against cases computed by hand."""
from __future__ import annotations

import numpy as np
import pytest

from wingalign.metrology.spc import D2, E2, individuals, western_electric


def test_limits_from_the_average_moving_range_by_hand():
    # x = 1, 3, 2, 4, 3: moving ranges 2, 1, 2, 1 -> MR-bar 1.5; mean 13/5 = 2.6
    ch = individuals([1, 3, 2, 4, 3])
    assert ch.moving_ranges.tolist() == [2, 1, 2, 1]
    assert ch.mr_bar == pytest.approx(1.5)
    assert ch.center == pytest.approx(2.6)
    assert ch.ucl == pytest.approx(2.6 + 2.66 * 1.5)  # 6.59
    assert ch.lcl == pytest.approx(2.6 - 2.66 * 1.5)  # -1.39
    assert ch.sigma == pytest.approx(1.5 / 1.128)
    assert E2 == pytest.approx(3 / D2, abs=1e-3)  # the textbook constants agree with each other
    assert ch.flags == ((), (), (), (), ())


def test_rule_1_one_point_beyond_three_sigma_strictly():
    assert western_electric([0, 3.5, -3.1, 1.0], 0.0, 1.0) == ((), (1,), (1,), ())
    # 3.0 is on the limit, not beyond it; with 3.5 two points earlier it is rule 2's second of three
    assert western_electric([0, 3.5, -3.1, 3.0], 0.0, 1.0) == ((), (1,), (1,), (2,))


def test_rule_2_two_of_three_beyond_two_sigma_on_one_side():
    assert western_electric([2.5, 0, 2.1], 0.0, 1.0)[2] == (2,)
    assert western_electric([2.5, 0, -2.1], 0.0, 1.0)[2] == ()  # opposite sides: no run
    assert western_electric([-2.5, -2.2], 0.0, 1.0) == ((), ())  # the window is three points: none yet
    assert western_electric([0, -2.5, -2.2], 0.0, 1.0) == ((), (), (2,))
    assert western_electric([2.5, 0, 2.0], 0.0, 1.0)[2] == ()  # on the 2-sigma line is not beyond it


def test_rule_3_four_of_five_beyond_one_sigma():
    flags = western_electric([1.5, 1.2, 0.5, 1.1, 1.3], 0.0, 1.0)
    assert flags[4] == (3,) and flags[3] == ()
    assert western_electric([1.5, 1.2, 0.5, 0.9, 1.3], 0.0, 1.0)[4] == ()  # three of five


def test_rule_4_eight_in_a_row_on_one_side():
    assert western_electric([0.1] * 8, 0.0, 1.0)[7] == (4,)
    assert western_electric([0.1] * 7 + [-0.1], 0.0, 1.0) == ((),) * 8
    assert western_electric([-0.2] * 9, 0.0, 1.0)[7:] == ((4,), (4,))


def test_a_shift_is_flagged_in_a_real_chart():
    # ten values near 1, then a jump to 5: the jump breaks rule 1 against the chart's own limits
    x = [1.0, 1.1, 0.9, 1.0, 1.05, 0.95, 1.0, 1.1, 0.9, 1.0, 5.0]
    ch = individuals(x)
    assert 1 in ch.flags[-1]
    assert x[-1] > ch.ucl


def test_no_spread_breaks_no_rule_and_short_series():
    ch = individuals([2.0] * 10)
    assert ch.mr_bar == 0 and ch.ucl == ch.lcl == 2.0 and all(f == () for f in ch.flags)
    one = individuals([3.0])
    assert one.center == 3.0 and one.ucl is None and one.lcl is None
    assert individuals([]).center is None
    with pytest.raises(ValueError, match="finite"):
        individuals([1.0, np.nan])
