"""A disc whose rods fold under their preload: the failed preload says why (measured in the screening)."""

from __future__ import annotations

import pytest

from pig_exudyn.errors import SimulationError
from pig_exudyn.simulate.preload import folding_hint, preloaded_system

#: morris-008 of the first screening draft: interference 1.5 mm, 30 mm rods, stiff tips -> preload failed
FOLDING = {"disc.interference": 0.0015, "disc.rod_length": 0.03, "contact.stiffness": 310723.0}


def test_the_paper_set_stands_upright(paper_config):
    assert folding_hint(paper_config) == ""  # ~15 N x 20 mm = 0.3 N*m against k3 = 1.15 N*m/rad


def test_folding_rods_fail_the_preload_with_the_reason(paper_config):
    config = paper_config.replace(**FOLDING)
    hint = folding_hint(config)
    assert "fold back" in hint and "disc.k_axial 1.15 N*m/rad" in hint
    with pytest.raises(SimulationError) as info:
        preloaded_system(config)
    message = str(info.value)
    assert "preload (steady sliding) solve failed" in message and "fold back" in message and "\n" not in message
