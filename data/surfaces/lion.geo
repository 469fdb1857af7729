// Stand-in for lion.off (origin unknown, not copied): an open shell that must be refused
// as a tool, far from the origin like the original, an ellipsoidal band cut at latitudes
// -60 and 50 degrees, whose two boundary loops have 18 edges each (36 open edges, as the
// original has), in the original's bounding box.
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1, -Pi/3, 50*Pi/180, 2*Pi};
Dilate{{0, 0, 0}, {0.36, 0.46, 0.48}}{ Volume{1}; }
Translate{40.55, 0.536, -13.865}{ Volume{1}; }
Transfinite Curve{:} = 19;
Physical Surface("open band") = {1};
Mesh.MeshSizeMax = 0.03;
