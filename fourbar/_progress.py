"""Progress bars on long work (foundation layer): one tqdm bar, the notebook form in Jupyter."""

import numpy as np

__all__ = ["progress_bar"]


def progress_bar(total, progress, what, unit="it"):
    """A tqdm bar (``tqdm.auto``: the notebook widget in Jupyter, text in a terminal) shown only once
    the work has taken a second, or None if ``progress`` is False or tqdm is missing (it is optional:
    ``pip install fourbar[design]``). ``total`` None: a counter without an end."""
    if not (progress is None or isinstance(progress, (bool, np.bool_))):
        raise ValueError(f"progress must be True, False or None (a bar on long work), got {progress!r}")
    if not progress and progress is not None:
        return None
    try:
        from tqdm.auto import tqdm
    except ImportError:
        return None
    return tqdm(total=total, desc=what, unit=unit, delay=1.0, leave=False)
