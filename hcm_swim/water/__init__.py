"""The water and the other media: forces on panels, in Python and in C.

``fluid``: the quasi-steady strip model (drag, skin friction, added mass with Kirchhoff's terms,
buoyancy, the trailing-edge term), the numpy reference; ``water_plugin``: the same model as the
MuJoCo engine plugin ``hcm.water`` compiled from ``native/`` (the extension module itself is
``hcm_swim._water_plugin``); ``medium``: vacuum, air or water around the bare clip.
"""
