"""ISO/TS 15066:2016 Annex A body model: per body region the effective stiffness [N/m],
effective mass [kg] and maximum permissible forces [N] (Tables A.2 and A.3)."""

from mrms import _core

BodyRegion = _core.iso15066.BodyRegion
regions = _core.iso15066.regions
region = _core.iso15066.region

__all__ = ["BodyRegion", "regions", "region"]
