#!/bin/sh
# Seeds for pvr-readers-fuzzer: small valid files of each reader family, each
# behind the byte that picks its family (readers_fuzzer.cpp's table).
# Usage: make_reader_seeds.sh SOURCE_DIR SHARED_DATA_DIR OUT_DIR
set -eu
src=$1 data=$2 out=$3
mkdir -p "$out"
seed() {  # seed FAMILY NAME: the family byte, then stdin
  { printf "\\$(printf %03o "$1")"; cat; } > "$out/$2"
}
# 0 SLC: an 4x3x2 raw volume with an empty icon.
printf '11111\n4 3 2 8\n1.0 1.0 1.0\n1 6 0 0\n0 0 X\n24 X\n' | { cat; printf 'ABCDEFGHIJKLMNOPQRSTUVWX'; } | seed 0 slc
# 1 NRRD, 2 MetaImage: 3x3x2 bytes.
{ printf 'NRRD0004\ntype: uint8\ndimension: 3\nsizes: 3 3 2\nspacings: 1 1 2\nencoding: raw\n\n'; printf 'ABCDEFGHIJKLMNOPQR'; } | seed 1 nrrd
{ printf 'NDims = 3\nDimSize = 3 3 2\nElementSpacing = 1 1 1\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n'; printf 'ABCDEFGHIJKLMNOPQR'; } | seed 2 mha
# 3 legacy VTK structured points, 4 unstructured grid.
printf '# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\nSPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA 8\nSCALARS s float 1\nLOOKUP_TABLE default\n0 1 2 3 4 5 6 7\n' | seed 3 vtk_points
seed 4 vtk_grid < "$data/tets/tetraMesh.vtk"
# 5 .tet, 6 TetGen .node (the fuzzer writes its .ele).
printf 'TET\n4 1\n0 0 0 0\n1 0 0 1\n0 1 0 2\n0 0 1 3\n0 1 2 3\n' | seed 5 tet
printf '4 3 1 0\n1 0 0 0 0\n2 1 0 0 1\n3 0 1 0 2\n4 0 0 1 3\n' | seed 6 node
# 7 PLOT3D: a 2x2x2 grid and its Q file, big-endian.
python3 - "$out/p3d" <<'PY'
import struct, sys
xyz = struct.pack(">3i", 2, 2, 2) + b"".join(struct.pack(">8f", *[float((i >> a) & 1) for i in range(8)]) for a in range(3))
q = struct.pack(">3i4f", 2, 2, 2, 0.5, 0.0, 1e6, 0.0) + b"".join(struct.pack(">8f", *[1.0 + 0.1 * i for i in range(8)]) for _ in range(5))
open(sys.argv[1], "wb").write(bytes([7]) + xyz + q)
PY
# 8 ESRI ASCII, 9 USGS DEM, 10 SRTM (too big: a cut one is a seed for the size check).
seed 8 asc < "$data/terrain/landlab_west_bijou_escarpment_129x67.asc"
seed 9 usgs < "$src/../shared/bad/repro_usgs_y1e300.dem"
head -c 4000 /dev/zero | seed 10 hgt
# 11 raw DEM (the fuzzer picks the layout by size).
printf 'ABCDEFGHIJKLMNOPQRSTUVWX' | seed 11 raw
# 12 transfer functions, 13 features.
seed 12 tf < "$src/data/tf/neghip.tf"
printf '# a vent and a ridge\npoint 3 4\nline 1 1 5 6 7 2\n' | seed 13 features
# 14 .vti, 15 .vtu: the files VTK wrote.
n=0
for f in "$src"/tests/data/vtk_xml/*.vti "$src"/tests/data/vtk_xml/*.pvti; do n=$((n + 1)); seed 14 "vti_$n" < "$f"; done
for f in "$src"/tests/data/vtk_xml/*.vtu "$src"/tests/data/vtk_xml/*.pvtu; do n=$((n + 1)); seed 15 "vtu_$n" < "$f"; done
# 16 GeoTIFF DEMs: baseline TIFFs written here, 6x4 int16 and 5x3 float32 with a
# GDAL NODATA tag (42113), one strip each, little- and big-endian.
python3 - "$out" <<'PY'
import struct, sys
def tiff(endian, width, height, bits, fmt, values, nodata=None):
    e = "<" if endian == "II" else ">"
    data = b"".join(struct.pack(e + ("h" if fmt == 2 else "f"), v) for v in values)
    tags = [(256, 3, 1, width), (257, 3, 1, height), (258, 3, 1, bits), (259, 3, 1, 1), (262, 3, 1, 1),
            (273, 4, 1, 0), (277, 3, 1, 1), (278, 3, 1, height), (279, 4, 1, len(data)), (339, 3, 1, fmt)]
    extra = b""
    if nodata is not None:
        extra = nodata.encode() + b"\0"
        tags.append((42113, 2, len(extra), 0))
    ifd_size = 2 + 12 * len(tags) + 4
    data_at = 8 + ifd_size
    extra_at = data_at + len(data)
    out = (b"II*\0" if endian == "II" else b"MM\0*") + struct.pack(e + "I", 8) + struct.pack(e + "H", len(tags))
    for tag, kind, count, value in tags:
        if tag == 273: value = data_at
        if tag == 42113: value = extra_at
        packed = struct.pack(e + "H", value) + b"\0\0" if kind == 3 else struct.pack(e + "I", value)
        out += struct.pack(e + "HHI", tag, kind, count) + packed
    return out + struct.pack(e + "I", 0) + data + extra
open(sys.argv[1] + "/tif_1", "wb").write(bytes([16]) + tiff("II", 6, 4, 16, 2, [i * 7 % 50 for i in range(24)]))
open(sys.argv[1] + "/tif_2", "wb").write(bytes([16]) + tiff("MM", 5, 3, 32, 3, [0.5 * i for i in range(15)], "-9999"))
PY
