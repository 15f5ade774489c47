"""Checks a picture of scripts/render.py: the target is drawn in colour (the plastic-strain scale:
saturated pixels) and the impactor in grey (unsaturated, darker than the white background), each on
at least `share` of the pixels.    python3 check_picture.py PICTURE.png [share]"""
import sys

import matplotlib.image

picture, share = sys.argv[1], float(sys.argv[2]) if len(sys.argv) > 2 else 0.01
rgb = matplotlib.image.imread(picture)[..., :3]
spread = rgb.max(axis=2) - rgb.min(axis=2)
coloured = (spread > 0.15).mean()
grey = ((spread < 0.05) & (rgb.mean(axis=2) > 0.3) & (rgb.mean(axis=2) < 0.8)).mean()
print(f"  {picture}: target (coloured) {100 * coloured:.1f} % of the pixels, impactor (grey) {100 * grey:.1f} %")
problems = [what for what, s in (("the target", coloured), ("the impactor", grey)) if s < share]
for what in problems:
    print(f"FAIL: {picture}: {what} is not drawn")
sys.exit(1 if problems else 0)
