#!/usr/bin/env python3
"""Regenerates the bad-mesh corpus in this directory (deterministic). tests/mesh/bad_input_test.cpp
lists the error each file must produce; ok_* files are awkward but valid and must load."""
import random
import struct

def w(name, data):
    if isinstance(data, str):
        data = data.encode()
    with open(name, 'wb') as f:
        f.write(data)

tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
ply_xyz = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
xyz3 = struct.pack('<9f', 0, 0, 0, 1, 0, 0, 0, 1, 0)
r = random.Random(42)

w('empty.obj', b'')
w('empty.ply', b'')
w('garbage.obj', bytes(r.randrange(256) for _ in range(512)))
w('garbage_text.obj', "hello world\nthis is not a mesh\n")
w('garbage.ply', b'ply\nformat ascii 1.0\n' + bytes(r.randrange(1, 256) for _ in range(64)) + b'\n')
w('truncated.off', "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n")
w('truncated_binary.ply', ("ply\nformat binary_little_endian 1.0\n" + ply_xyz +
  "element face 1\nproperty list uchar int vertex_indices\nend_header\n").encode() + xyz3 + struct.pack('<B3i', 4, 0, 1, 2))  # a quad cut off before its last index
w('index_zero.obj', tri + "f 0 1 2\n")
w('index_out_of_range.obj', tri + "f 1 2 4\n")
w('index_out_of_range.off', "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")
w('index_out_of_range.ply', ("ply\nformat binary_little_endian 1.0\n" + ply_xyz +
  "element face 1\nproperty list uchar int vertex_indices\nend_header\n").encode() + xyz3 + struct.pack('<B3i', 3, 0, 1, 3))
w('negative_before_first.obj', tri + "f -1 -2 -4\n")
w('nan.obj', "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n")
w('inf.obj', "v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n")
w('huge_1e308.obj', "v 0 0 0\nv 1 0 1e308\nv 0 1 0\nf 1 2 3\n")
w('nan.ply', ("ply\nformat binary_little_endian 1.0\n" + ply_xyz +
  "element face 1\nproperty list uchar int vertex_indices\nend_header\n").encode()
  + struct.pack('<9f', 0, 0, 0, 1, 0, float('nan'), 0, 1, 0) + struct.pack('<B3i', 3, 0, 1, 2))
w('two_vertex_face.obj', tri + "f 1 2\n")
w('two_vertex_face.off', "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n")
w('repeated_vertex.obj', tri + "f 1 2 2\n")
w('zero_area.obj', "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n")
w('duplicate_face.obj', quad + "f 1 2 3\nf 1 3 4\nf 2 3 1\n")
w('edge_three_faces.obj', "v 0 0 0\nv 0 0 1\nv 1 0 0\nv -1 0 0\nv 0 1 0\nf 1 2 3\nf 2 1 4\nf 1 2 5\n")
w('bowtie.obj', "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n")
w('flipped.obj', quad + "f 1 2 3\nf 1 4 3\n")
w('isolated_vertex.obj', tri + "v 5 5 5\nf 1 2 3\n")
w('absurd_counts.off', "OFF\n2000000000 2000000000 0\n0 0 0\n")
w('absurd_counts.ply', "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
  "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n")
w('absurd_list.ply', ("ply\nformat binary_little_endian 1.0\n" + ply_xyz +
  "element face 1\nproperty list uint int vertex_indices\nend_header\n").encode() + xyz3 + struct.pack('<I3i', 0xFFFFFFF0, 0, 1, 2))
w('big_endian.ply', "ply\nformat binary_big_endian 1.0\nelement vertex 0\nproperty float x\nend_header\n")
w('long_line.obj', tri + "# " + "x" * 65536 + "\nf 1 2 " + "3" * 65536 + "\n")
w('zero_normal.obj', tri + "vn 0 0 1\nvn 0 0 0\nf 1//1 2//1 3//2\n")
w('normals_partial.obj', quad + "vn 0 0 1\nf 1//1 2//1 3//1\nf 1 3 4\n")
w('unknown_statement.obj', tri + "fx 1 2 3\n")
# Awkward but valid: must load.
w('ok_bom_crlf.obj', b'\xef\xbb\xbf' + (quad + "# comment\nf 1 2 3 4\n").replace('\n', '\r\n').encode())
w('ok_crlf.off', "OFF\r\n# comment\r\n4 1 0\r\n0 0 0\r\n1 0 0\r\n1 1 0\r\n0 1 0\r\n4 0 1 2 3\r\n")
w('ok_long_line.obj', "".join(f"v {i} {i*i % 7} 0\n" for i in range(3)) + "# " + "y" * 65536 + "\nf 1 2 3\n")
