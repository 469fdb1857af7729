// Stand-in for libigl's screwdriver.off (origin unknown, not copied): a long thin closed
// shell with a sharp tip, along z in the original's bounding box: a handle, a shaft and a
// cone that ends in a point.
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, -0.04435, 0, 0, 0.042, 0.0146};
Cylinder(2) = {0, 0, -0.0024, 0, 0, 0.0360, 0.0035};
Cone(3) = {0, 0, 0.0336, 0, 0, 0.01076, 0.0035, 0};
BooleanUnion{ Volume{1}; Delete; }{ Volume{2, 3}; Delete; }
Mesh.MeshSizeMax = 0.002;
Mesh.MeshSizeMin = 0.0006;
Mesh.MeshSizeFromCurvature = 12;
