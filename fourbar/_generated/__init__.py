# GENERATED FILE: do not edit by hand.
# Regenerate with: python -m fourbar.codegen
"""Generated NumPy code (see :mod:`fourbar.codegen`). Never edit by hand."""
