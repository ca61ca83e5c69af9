"""wingalign.model: what a cell *is*, read from its file.

``hardware`` (the frozen :class:`Hardware` of wing, positioners, limits, cups and servo
settings, and the :class:`Cell` = hardware + :class:`Move`), ``validate`` (the physics
checks every cell passes, file or API), ``schema`` (the cell file's keys and units,
pydantic), ``cell`` (the loader, ``load_cell``; re-exports the dataclasses), ``units``
(pint, SI inside) and ``errors`` (the input-error types). Imports nothing of wingalign
outside itself; everything else may import it.
"""
