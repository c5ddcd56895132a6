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
