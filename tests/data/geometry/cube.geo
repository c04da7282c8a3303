// Unit cube [0, 1]^3 for the gmsh path of sphcli.geometry.mesh (surfaces get meshed).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Mesh.MeshSizeMax = 0.4;
