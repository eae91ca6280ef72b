"""Text of results, shared by every layer (foundation): pose lists (utilisation numbers:
:mod:`fourbar.model.limits`, which knows when a limit is exceeded)."""
import numpy as np

__all__ = ["format_poses"]


def format_poses(idx):
    """1-based pose numbers as a compact text: ``[4, 5, 6, 8]`` (0-based) -> ``"poses 5-7, 9"``."""
    nums = sorted({int(i) + 1 for i in np.atleast_1d(idx)})
    if not nums:
        return "no pose"
    runs, start, prev = [], nums[0], nums[0]
    for k in nums[1:] + [None]:
        if k is not None and k == prev + 1:
            prev = k
            continue
        runs.append(f"{start}" if start == prev else f"{start}-{prev}")
        if k is not None:
            start = prev = k
    return ("pose " if len(nums) == 1 else "poses ") + ", ".join(runs)
