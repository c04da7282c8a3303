"""Geometry: shapes as signed-distance functions, lattice fills and wall-particle bands.

- `shapes`: analytic shapes (box, sphere, cylinder, polygon), heightmaps, unions and
  differences, all with ``signed_distance`` (negative inside), ``contains``, ``bounds``
  and ``volume``; `build_shape` turns a case shape model into one of them.
- `mesh`: closed triangle surfaces (STL, OBJ, .msh, ... via meshio; .geo via gmsh), with a
  winding-number inside test and exact point-triangle distances.
- `lattice`: the particle lattice ``origin + (k + 1/2) * spacing``, fills of shapes, wall
  bands behind a surface with their normals, and removal of points near other points.
"""

from sphcli import kernel_cache  # noqa: F401  (numba's cache folder, before any kernel)
