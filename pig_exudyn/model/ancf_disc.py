"""Former home of the ANCF ring disc, now the package :mod:`pig_exudyn.model.ancf`.

Only :func:`ring_mode_groups` is re-exported here, for :mod:`pig_exudyn.simulate.linearise`, which
imports it from this name; everything else is imported from :mod:`pig_exudyn.model.ancf`.
"""

from __future__ import annotations

from pig_exudyn.model.ancf import ring_mode_groups

__all__ = ["ring_mode_groups"]
