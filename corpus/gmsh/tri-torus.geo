// Tool: a closed triangle shell, a torus (OpenCASCADE kernel) of radii 1.0 and 0.35 about
// (2.04, 1.95, 2.02), its axis turned 0.4 rad about y from z; mesh size 0.2. Only the surface
// is in a physical group: the file holds its triangles alone (no volume: a closed-shell tool).
SetFactory("OpenCASCADE");
General.NumThreads = 1;
Mesh.Algorithm = 6;
Mesh.MeshSizeMin = 0.2;
Mesh.MeshSizeMax = 0.2;
Torus(1) = {0, 0, 0, 1.0, 0.35};
Rotate{{0, 1, 0}, {0, 0, 0}, 0.4} { Volume{1}; }
Translate{2.04, 1.95, 2.02} { Volume{1}; }
Physical Surface("torus", 1) = Boundary{ Volume{1}; };
