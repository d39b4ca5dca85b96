// tank.geo -- the one description of the solid geometry of the case:
// the tank [tx0,tx1]x[ty0,ty1]x[tz0,tz1] minus the box obstacle
// [bx0,bx1]x[by0,by1]x[tz0,bz1], cut by the planes of the water column's faces
// (x = wx0, z = wz1) so that the box and the column lie on cell faces.
// Hexahedra by transfinite meshing + recombination; each curve gets
// ceil(length/dx) cells, so cells are at most dx and every lattice block is
// uniform.
//
// The numbers come from ../caseParameters through Allrun:
//   gmsh -3 -format msh22 -setnumber dx 0.04 -setnumber tx0 0 ... tank.geo
// Patches (physical surfaces): walls, obstacle, atmosphere (the open roof).

SetFactory("OpenCASCADE");

DefineConstant[ dx = 0.04 ];
// the other numbers have no default on purpose (one source: caseParameters);
// gmsh stops with "Unknown variable" if one is missing.

// lattice planes
X[] = {tx0, bx0, bx1, wx0, tx1};
Y[] = {ty0, by0, by1, ty1};
Z[] = {tz0, bz1, wz1, tz1};
For i In {0:#X[]-2}
  If (X[i+1] <= X[i]) Error("tank.geo: need tx0 < bx0 < bx1 < wx0 < tx1"); Abort; EndIf
EndFor
For i In {0:#Y[]-2}
  If (Y[i+1] <= Y[i]) Error("tank.geo: need ty0 < by0 < by1 < ty1"); Abort; EndIf
EndFor
For i In {0:#Z[]-2}
  If (Z[i+1] <= Z[i]) Error("tank.geo: need tz0 < bz1 < wz1 < tz1"); Abort; EndIf
EndFor

// one box per lattice block, except the obstacle's block (i=1, j=1, k=0)
v = 0;
For i In {0:#X[]-2}
  For j In {0:#Y[]-2}
    For k In {0:#Z[]-2}
      If (!(i == 1 && j == 1 && k == 0))
        v += 1;
        Box(v) = {X[i], Y[j], Z[k], X[i+1]-X[i], Y[j+1]-Y[j], Z[k+1]-Z[k]};
      EndIf
    EndFor
  EndFor
EndFor
// conformal interfaces between the blocks
BooleanFragments{ Volume{1:v}; Delete; }{}

// transfinite counts from each curve's length
c[] = Curve{:};
For n In {0:#c[]-1}
  bb[] = BoundingBox Curve{c[n]};
  len = Sqrt((bb[3]-bb[0])^2 + (bb[4]-bb[1])^2 + (bb[5]-bb[2])^2);
  Transfinite Curve{c[n]} = Ceil(len/dx - 1e-9) + 1;
EndFor
Transfinite Surface{:};
Recombine Surface{:};
Transfinite Volume{:};

e = 1e-6;
walls[] = Surface In BoundingBox{tx0-e, ty0-e, tz0-e, tx0+e, ty1+e, tz1+e};
walls[] += Surface In BoundingBox{tx1-e, ty0-e, tz0-e, tx1+e, ty1+e, tz1+e};
walls[] += Surface In BoundingBox{tx0-e, ty0-e, tz0-e, tx1+e, ty0+e, tz1+e};
walls[] += Surface In BoundingBox{tx0-e, ty1-e, tz0-e, tx1+e, ty1+e, tz1+e};
walls[] += Surface In BoundingBox{tx0-e, ty0-e, tz0-e, tx1+e, ty1+e, tz0+e};
obst[]  = Surface In BoundingBox{bx0-e, by0-e, tz0-e, bx0+e, by1+e, bz1+e};
obst[] += Surface In BoundingBox{bx1-e, by0-e, tz0-e, bx1+e, by1+e, bz1+e};
obst[] += Surface In BoundingBox{bx0-e, by0-e, tz0-e, bx1+e, by0+e, bz1+e};
obst[] += Surface In BoundingBox{bx0-e, by1-e, tz0-e, bx1+e, by1+e, bz1+e};
obst[] += Surface In BoundingBox{bx0-e, by0-e, bz1-e, bx1+e, by1+e, bz1+e};
roof[]  = Surface In BoundingBox{tx0-e, ty0-e, tz1-e, tx1+e, ty1+e, tz1+e};

Physical Surface("walls") = walls[];
Physical Surface("obstacle") = obst[];
Physical Surface("atmosphere") = roof[];
Physical Volume("fluid") = Volume{:};
