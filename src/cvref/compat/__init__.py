"""Compatibility profiles: drop-in emulations of the oracles' conventions.

- ``cvref.compat.opencv``: OpenCV's names, signatures, constants and numbers.
- ``cvref.compat.skimage``: scikit-image's.

Profiles hold no maths of their own beyond what the emulated library does
differently; they call the core with that library's conventions. They never import
the library they emulate.
"""
