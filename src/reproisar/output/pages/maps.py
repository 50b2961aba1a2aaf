"""The claim map's page: registered here with its title and place, rendered by its own rule (``map_page``) with
the builder :func:`reproisar.output.maps_report.map_section`, which reads the map's tables."""

from __future__ import annotations

from . import register_page

PAGE = register_page("maps", "Where each claim holds: the claim map", 40)
