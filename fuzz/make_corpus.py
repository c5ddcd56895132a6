#!/usr/bin/env python3
"""Writes the seed corpus fuzz/corpus/<format>/: small valid files and typical malformed ones.
Run from anywhere; crash reproducers found by fuzzing are added by hand as regress-*."""
import gzip, os, struct, zlib

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")

def put(fmt, name, data):
    d = os.path.join(root, fmt)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())

tet_v = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
tet_f = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]

# OBJ
put("obj", "tet.obj", "# tet\n" + "".join(f"v {x} {y} {z}\n" for x, y, z in tet_v) + "".join(f"f {a+1} {b+1} {c+1}\n" for a, b, c in tet_f))
put("obj", "forms.obj", "o q\r\nv 0 0 0 1\r\nv 1 0 0\r\nv 1 1 0\r\nv 0 1 0\r\nvt 0 0\r\nvn 0 0 1\r\nf 1/1 2/1/1 3//1 \\\r\n 4\r\nf -4 -3 -1\r\ng x\r\ns off\r\n")
put("obj", "bad-index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
put("obj", "nan.obj", "v 0 nan 0\n")
put("obj", "short.obj", "v 0 0\nf 1 1\n")

# STL
def stl_bin(tris, header=b"binary"):
    h = header.ljust(80, b"\0")
    body = b"".join(struct.pack("<12fH", 0, 0, 0, *a, *b, *c, 0) for a, b, c in tris)
    return h + struct.pack("<I", len(tris)) + body
tris = [tuple(tet_v[i] for i in f) for f in tet_f]
put("stl", "tet-bin.stl", stl_bin(tris))
put("stl", "solid-bin.stl", stl_bin(tris, b"solid but binary"))
put("stl", "trunc-bin.stl", stl_bin(tris)[:-7])
put("stl", "tet-ascii.stl", "solid t\n" + "".join("facet normal 0 0 0\n outer loop\n" + "".join(f"  vertex {x} {y} {z}\n" for x, y, z in t) + " endloop\nendfacet\n" for t in tris) + "endsolid t\nsolid u\nendsolid u\n")
put("stl", "trunc-ascii.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n")

# OFF
put("off", "tet.off", "OFF\n# comment\n4 4 6\n" + "".join(f"{x} {y} {z}\n" for x, y, z in tet_v) + "".join(f"3 {a} {b} {c}\n" for a, b, c in tet_f))
put("off", "coff-quad.off", "COFF 4 1 0\n0 0 0 255 0 0 255\n1 0 0 255 0 0 255\n1 1 0 255 0 0 255\n0 1 0 255 0 0 255\n4 0 1 2 3 1 0 0\n")
put("off", "noff.off", "NOFF\n3 1\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n")
put("off", "bad-index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")
put("off", "huge.off", "OFF\n999999999 1 0\n0 0 0\n")

# PLY
def ply_header(fmt, nv, nf, extra=""):
    return (f"ply\nformat {fmt} 1.0\ncomment seed\nelement vertex {nv}\nproperty float x\nproperty float y\nproperty float z\n{extra}"
            f"element face {nf}\nproperty list uchar int vertex_indices\nelement edge 0\nproperty int vertex1\nend_header\n")
put("ply", "tet-ascii.ply", ply_header("ascii", 4, 4) + "".join(f"{x} {y} {z}\n" for x, y, z in tet_v) + "".join(f"3 {a} {b} {c}\n" for a, b, c in tet_f))
for fmt, e in (("binary_little_endian", "<"), ("binary_big_endian", ">")):
    body = b"".join(struct.pack(e + "3f", *v) for v in tet_v) + b"".join(struct.pack(e + "B3i", 3, *f) for f in tet_f)
    put("ply", f"tet-{fmt}.ply", ply_header(fmt, 4, 4).encode() + body)
put("ply", "double-ushort.ply", b"ply\r\nformat binary_little_endian 1.0\r\nelement vertex 3\r\nproperty double x\r\nproperty double y\r\nproperty double z\r\nproperty uchar red\r\nelement face 1\r\nproperty list ushort uint vertex_index\r\nend_header\r\n"
    + b"".join(struct.pack("<3dB", *v, 7) for v in tet_v[:3]) + struct.pack("<H3I", 3, 0, 1, 2))
put("ply", "lying-count.ply", ply_header("binary_little_endian", 4000000000, 1).encode() + b"\0" * 20)
put("ply", "bad-index.ply", ply_header("ascii", 3, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")

# NRRD: a 3x3x2 uint8 label volume, float, gzip, ascii, detached
lab = bytes([0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 1, 1, 1, 0, 1, 0])
def nrrd(typ, enc, data, extra=""):
    return (f"NRRD0004\ntype: {typ}\ndimension: 3\nsizes: 3 3 2\nspace directions: (0.5,0,0) (0,0.5,0) (0,0,1)\n"
            f"space origin: (1,2,3)\nendian: little\nencoding: {enc}\n{extra}\n").encode() + data
put("nrrd", "label-raw.nrrd", nrrd("uint8", "raw", lab))
put("nrrd", "float-gzip.nrrd", nrrd("float", "gzip", gzip.compress(struct.pack("<18f", *[v - 0.5 for v in lab]))))
put("nrrd", "short-big.nrrd", nrrd("short", "raw", struct.pack(">18h", *lab)).replace(b"endian: little", b"endian: big"))
put("nrrd", "ascii.nrrd", nrrd("double", "ascii", " ".join(str(v) for v in lab).encode() + b"\n"))
put("nrrd", "detached.nhdr", b"NRRD0005\ntype: int16\ndimension: 3\nsizes: 4 4 4\nspacings: 1 1 1\nendian: big\nencoding: raw\nbyte skip: -1\ndata file: x.raw\n")
put("nrrd", "oblique.nrrd", nrrd("uint8", "raw", lab).replace(b"(0,0.5,0)", b"(0.1,0.5,0)"))
put("nrrd", "trunc.nrrd", nrrd("uint16", "raw", lab))
put("nrrd", "bomb.nrrd", nrrd("uint8", "gzip", gzip.compress(b"\0" * 4096)).replace(b"sizes: 3 3 2", b"sizes: 100000 100000 100000"))

# MetaImage
def mha(typ, data, extra=""):
    return (f"ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n{extra}"
            f"TransformMatrix = 1 0 0 0 1 0 0 0 -1\nOffset = 1 2 3\nElementSpacing = 0.5 0.5 1\nDimSize = 3 3 2\n"
            f"ElementType = {typ}\nElementDataFile = LOCAL\n").encode() + data
put("metaimage", "label.mha", mha("MET_UCHAR", lab))
put("metaimage", "float-zlib.mha", mha("MET_FLOAT", zlib.compress(struct.pack("<18f", *lab)), "CompressedData = True\n"))
put("metaimage", "ushort-msb.mha", mha("MET_USHORT", struct.pack(">18H", *lab)).replace(b"MSB = False", b"MSB = True"))
put("metaimage", "ascii.mha", mha("MET_DOUBLE", " ".join(map(str, lab)).encode()).replace(b"BinaryData = True", b"BinaryData = False"))
put("metaimage", "detached.mhd", b"ObjectType = Image\nNDims = 3\nDimSize = 8 8 8\nElementType = MET_CHAR\nHeaderSize = -1\nElementDataFile = x.raw\n")
put("metaimage", "rotated.mha", mha("MET_UCHAR", lab).replace(b"1 0 0 0 1 0 0 0 -1", b"0 1 0 1 0 0 0 0 1"))
put("metaimage", "trunc.mha", mha("MET_INT", lab))

# Tetrahedral meshes (VTU, Gmsh, Medit, TetGen): the unit cube as six positively oriented
# tetrahedra around its diagonal (regions 1 and 2), with its 12 outward boundary triangles.
cube_v = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
def orient(a, b, c, d):
    u, v, w = ([q[i] - a[i] for i in range(3)] for q in (b, c, d))
    return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])
cube_t = []
for a, b in ((1, 2), (1, 4), (2, 1), (2, 4), (4, 1), (4, 2)):
    t = [0, a, a + b, 7]
    if orient(*(cube_v[i] for i in t)) < 0:
        t[1], t[2] = t[2], t[1]
    cube_t.append(tuple(t))
cube_r = [1, 1, 1, 2, 2, 2]
faces = {}
for t in cube_t:
    for k in range(4):
        f = tuple(sorted(t[:k] + t[k + 1:]))
        faces.setdefault(f, []).append(t[k])
cube_b = []
for f, opp in faces.items():
    if len(opp) == 1:  # outward: the opposite vertex on the negative side
        cube_b.append(f if orient(*(cube_v[i] for i in f), cube_v[opp[0]]) < 0 else (f[0], f[2], f[1]))

# VTU: appended raw with UInt64 headers as certimesh writes it, and ascii with UInt32 headers,
# a comment and the boundary as triangle cells.
def vtu_appended():
    blocks = [struct.pack("<24d", *[c for p in cube_v for c in p]), struct.pack("<24i", *[i for t in cube_t for i in t]),
              struct.pack("<6q", *range(4, 28, 4)), bytes([10] * 6), struct.pack("<6i", *cube_r),
              struct.pack("<36i", *[i for f in cube_b for i in f])]
    off, at = [], 0
    for b in blocks:
        off.append(at)
        at += 8 + len(b)
    xml = (f'<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">\n'
           f'  <UnstructuredGrid>\n    <FieldData>\n      <DataArray type="Int32" Name="boundary_triangles" NumberOfTuples="12" NumberOfComponents="3" format="appended" offset="{off[5]}"/>\n    </FieldData>\n'
           f'    <Piece NumberOfPoints="8" NumberOfCells="6">\n      <Points>\n        <DataArray type="Float64" Name="Points" NumberOfComponents="3" format="appended" offset="{off[0]}"/>\n      </Points>\n'
           f'      <Cells>\n        <DataArray type="Int32" Name="connectivity" format="appended" offset="{off[1]}"/>\n'
           f'        <DataArray type="Int64" Name="offsets" format="appended" offset="{off[2]}"/>\n'
           f'        <DataArray type="UInt8" Name="types" format="appended" offset="{off[3]}"/>\n      </Cells>\n'
           f'      <CellData Scalars="region">\n        <DataArray type="Int32" Name="region" format="appended" offset="{off[4]}"/>\n      </CellData>\n'
           f'    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding="raw">\n   _').encode()
    return xml + b"".join(struct.pack("<Q", len(b)) + b for b in blocks) + b"\n  </AppendedData>\n</VTKFile>\n"
put("vtu", "cube-appended.vtu", vtu_appended())
cells = [list(t) for t in cube_t] + [list(f) for f in cube_b]
ends = []
for c in cells:
    ends.append((ends[-1] if ends else 0) + len(c))
put("vtu", "cube-ascii.vtu", '<?xml version="1.0"?>\n<!-- ascii arrays, boundary as triangle cells -->\n'
    '<VTKFile type="UnstructuredGrid" version="0.1" header_type="UInt32">\n<UnstructuredGrid>\n<Piece NumberOfPoints="8" NumberOfCells="18">\n'
    '<PointData></PointData>\n<Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">\n'
    + "\n".join(f"{x} {y} {z}" for x, y, z in cube_v) + '\n</DataArray></Points>\n<Cells>\n'
    '<DataArray type="Int64" Name="connectivity" format="ascii">' + " ".join(str(i) for c in cells for i in c) + '</DataArray>\n'
    '<DataArray type="Int64" Name="offsets" format="ascii">' + " ".join(map(str, ends)) + '</DataArray>\n'
    "<DataArray type='UInt8' Name='types' format='ascii'>" + " ".join("10" if len(c) == 4 else "5" for c in cells) + '</DataArray>\n'
    '</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n')

# Gmsh 4.1: as certimesh writes it (one volume entity per region, dense node tags), and with
# sparse node tags in two blocks, a skipped section, skipped line elements and physical tags.
def msh(node_tags, blocks_of_nodes, extra=""):
    s = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n" + extra
    s += "$Entities\n0 0 1 2\n1 0 0 0 1 1 1 1 1 0\n1 0 0 0 1 1 1 1 11 1 1\n2 0 0 0 1 1 1 1 12 1 1\n$EndEntities\n"
    s += f"$Nodes\n{len(blocks_of_nodes)} 8 {min(node_tags)} {max(node_tags)}\n"
    for idx in blocks_of_nodes:
        s += f"3 1 0 {len(idx)}\n" + "".join(f"{node_tags[i]}\n" for i in idx) + "".join("{} {} {}\n".format(*cube_v[i]) for i in idx)
    s += "$EndNodes\n$Elements\n4 19 1 19\n"
    for r in (1, 2):
        ts = [k for k in range(6) if cube_r[k] == r]
        s += f"3 {r} 4 {len(ts)}\n" + "".join(f"{k + 1} " + " ".join(str(node_tags[i]) for i in cube_t[k]) + "\n" for k in ts)
    s += "2 1 2 12\n" + "".join(f"{7 + k} " + " ".join(str(node_tags[i]) for i in f) + "\n" for k, f in enumerate(cube_b))
    s += f"1 1 1 1\n19 {node_tags[0]} {node_tags[7]}\n$EndElements\n"
    return s
put("gmsh", "cube.msh", msh([i + 1 for i in range(8)], [range(8)]))
put("gmsh", "cube-sparse.msh", msh([1000 * (i + 1) for i in range(8)], [range(0, 3), range(3, 8)],
    '$PhysicalNames\n2\n3 11 "inside"\n3 12 "outside"\n$EndPhysicalNames\n'))

# Medit: as certimesh writes it, and with comments, lower-case keywords, skipped sections and
# no Triangles (the boundary is then implied).
def medit(extra="", triangles=True, kw=lambda k: k):
    s = f"MeshVersionFormatted 2\n{kw('Dimension')} 3\n{extra}\n{kw('Vertices')}\n8\n" + "".join("{} {} {} 0\n".format(*p) for p in cube_v)
    s += f"\n{kw('Tetrahedra')}\n6\n" + "".join(" ".join(str(i + 1) for i in t) + f" {r}\n" for t, r in zip(cube_t, cube_r))
    if triangles:
        s += f"\n{kw('Triangles')}\n12\n" + "".join(" ".join(str(i + 1) for i in f) + " 1\n" for f in cube_b)
    return s + f"\n{kw('End')}\n"
put("medit", "cube.mesh", medit())
put("medit", "cube-extras.mesh", medit("# a comment\nEdges\n1\n1 2 0\nCorners\n2\n1 8\nRequiredVertices 1 1\n", False, str.lower))

# TetGen: .node, .ele and .face joined by "%%" lines (the target splits them there): 1-based
# with region attributes and a .face file; 0-based with a point attribute, boundary markers
# and no .face.
def tetgen(base, attrs, markers, face):
    node = f"# cube\n8 3 {attrs} {markers}\n" + "".join(f"{i + base} {x} {y} {z}" + " 0.5" * attrs + " 1" * markers + "\n" for i, (x, y, z) in enumerate(cube_v))
    ele = f"6 4 1\n" + "".join(f"{k + base} " + " ".join(str(i + base) for i in t) + f" {cube_r[k]}\n" for k, t in enumerate(cube_t))
    parts = [node, ele]
    if face:
        parts.append("12 1\n" + "".join(f"{k + base} " + " ".join(str(i + base) for i in f) + " 1\n" for k, f in enumerate(cube_b)))
    return "".join(p + "%%\n" for p in parts)
put("tetgen", "cube-1based", tetgen(1, 0, 0, True))
put("tetgen", "cube-0based", tetgen(0, 1, 1, False))
