"""foothold: bounded curved surface patches fitted to point clouds, and the contact of a robot
foot with them (Kanoulas et al., "Vision-Based Foothold Contact Reasoning using Curved Surface
Patches", Humanoids 2017).

Everything is implemented in the C++ library; this package is its pybind11 binding
(foothold._foothold), which only converts types. Units are meters and radians; names carry
their frames (p_W is a point in the world frame W, X_WL the pose of a patch frame L in W):
see docs/conventions.md and docs/user-guide.md.

Arrays: clouds are float32 (N, 3) or organized (H, W, 3) arrays; PointCloud.points is a view
of the cloud's own memory. Fits read (N, 3) float64 arrays in place (other dtypes are
converted). Errors: ValueError with the library's message, foothold.ParseError (a ValueError)
for files that cannot be parsed.
"""

from ._foothold import *  # noqa: F401,F403
from ._foothold import __version__  # noqa: F401
