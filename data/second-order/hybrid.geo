// Second-order test meshes (make.sh): a layer of hexahedra (extruded quadrangles), a layer of
// prisms (extruded triangles) beside it and, unless -setnumber pyramids 0, a block above the
// hexahedra meshed by tetrahedra, where Gmsh puts pyramids on the quadrangles they share.
// Only the physical groups are saved: the volumes and the bottom face.
DefineConstant[ pyramids = 1 ];
Point(1) = {0, 0, 0, 0.5}; Point(2) = {1, 0, 0, 0.5}; Point(3) = {1, 1, 0, 0.5}; Point(4) = {0, 1, 0, 0.5};
Point(5) = {2, 0, 0, 0.5}; Point(6) = {2, 1, 0, 0.5};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {2, 5}; Line(6) = {5, 6}; Line(7) = {6, 3};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Curve Loop(2) = {5, 6, 7, -2}; Plane Surface(2) = {2};
Transfinite Curve{1, 2, 3, 4, 5, 6, 7} = 3; Transfinite Surface{1}; Recombine Surface{1};
hexes[] = Extrude {0, 0, 0.5} { Surface{1}; Layers{1}; Recombine; };
prisms[] = Extrude {0, 0, 0.5} { Surface{2}; Layers{1}; Recombine; };
Physical Volume("hexes", 1) = {hexes[1]};
Physical Volume("prisms", 2) = {prisms[1]};
If (pyramids)
  tets[] = Extrude {0, 0, 0.5} { Surface{hexes[0]}; };  // not layered: tetrahedra and pyramids
  Physical Volume("tets and pyramids", 3) = {tets[1]};
EndIf
Physical Surface("bottom", 4) = {1, 2};
Mesh.MeshSizeMax = 0.5;
