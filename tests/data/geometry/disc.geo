// Disc of radius 1 about the origin, for the 2D gmsh path (its boundary curve gets meshed).
SetFactory("OpenCASCADE");
Disk(1) = {0, 0, 0, 1, 1};
Mesh.MeshSizeMax = 0.05;
