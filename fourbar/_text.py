"""Text of results, shared by every layer (foundation): pose lists and utilisation numbers."""
import numpy as np

__all__ = ["format_poses", "utilisation_number"]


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


def utilisation_number(u):
    """A utilisation to 3 significant digits, more where that would round an excess to 1."""
    for digits in range(3, 10):
        text = f"{u:.{digits}g}"
        if u <= 1.0 or float(text) > 1.0:
            return text
    return text
