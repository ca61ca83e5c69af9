"""wingalign.model: what a cell *is*, read from its file.

Holds the cell file loader and the immutable :class:`Cell` (positioners, wing, limits,
move), unit parsing (pint, SI inside) and the input-error types. Imports nothing of
wingalign's; everything else may import it.
"""
