#!/usr/bin/env python3
"""Regenerates the generated part of the meshes-from-the-wild corpus (deterministic): one small file
per glTF and STL reader feature in gltf/ and stl/, and one per repair case in repair/.
tests/mesh/wild_test.cpp says what each must give; README.md lists them. (The assimp/ folder
holds third-party files: see its README.md.)"""
import base64
import json
import math
import os
import struct
import urllib.parse

HERE = os.path.dirname(os.path.abspath(__file__))


def w(path, data):
    path = os.path.join(HERE, path)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(path, 'wb') as f:
        f.write(data)


# ---------------------------------------------------------------- glTF

FLOAT, UBYTE, USHORT, UINT = 5126, 5121, 5123, 5125
FMT = {FLOAT: 'f', UBYTE: 'B', USHORT: 'H', UINT: 'I'}
TYPE = {1: 'SCALAR', 2: 'VEC2', 3: 'VEC3', 4: 'VEC4'}


class Gltf:
    """A glTF document with one buffer; accessors are added tightly packed, 4-byte aligned."""

    def __init__(self):
        self.doc = {'asset': {'version': '2.0', 'generator': 'quintess make_corpus.py'},
                    'buffers': [], 'bufferViews': [], 'accessors': [], 'meshes': [], 'nodes': [],
                    'scenes': [{'nodes': []}], 'scene': 0}
        self.bin = bytearray()

    def view(self, data):
        while len(self.bin) % 4:
            self.bin.append(0)
        self.doc['bufferViews'].append({'buffer': 0, 'byteOffset': len(self.bin), 'byteLength': len(data)})
        self.bin += data
        return len(self.doc['bufferViews']) - 1

    def accessor(self, values, components, ctype=FLOAT, normalized=False, minmax=False):
        flat = [x for v in values for x in (v if components > 1 else [v])]
        data = struct.pack('<%d%s' % (len(flat), FMT[ctype]), *flat)
        a = {'bufferView': self.view(data), 'componentType': ctype, 'count': len(values), 'type': TYPE[components]}
        if normalized:
            a['normalized'] = True
        if minmax:
            a['min'] = [min(v[k] for v in values) for k in range(components)]
            a['max'] = [max(v[k] for v in values) for k in range(components)]
        self.doc['accessors'].append(a)
        return len(self.doc['accessors']) - 1

    def mesh(self, primitives, name=None):
        m = {'primitives': primitives}
        if name:
            m['name'] = name
        self.doc['meshes'].append(m)
        return len(self.doc['meshes']) - 1

    def node(self, root=True, **kw):
        self.doc['nodes'].append(kw)
        if root:
            self.doc['scenes'][0]['nodes'].append(len(self.doc['nodes']) - 1)
        return len(self.doc['nodes']) - 1

    def gltf(self, path, uri=None):
        """Embedded as a data URI, or with the buffer in the file `uri` next to it."""
        if uri:
            w(os.path.join(os.path.dirname(path), urllib.parse.unquote(uri)), bytes(self.bin))
            buffer = {'byteLength': len(self.bin), 'uri': uri}
        else:
            buffer = {'byteLength': len(self.bin),
                      'uri': 'data:application/octet-stream;base64,' + base64.b64encode(bytes(self.bin)).decode()}
        self.doc['buffers'] = [buffer]
        w(path, json.dumps(self.doc, indent=1) + '\n')

    def glb(self, path):
        self.doc['buffers'] = [{'byteLength': len(self.bin)}]
        text = json.dumps(self.doc).encode()
        text += b' ' * (-len(text) % 4)
        binary = bytes(self.bin) + b'\0' * (-len(self.bin) % 4)
        body = struct.pack('<II', len(text), 0x4E4F534A) + text + struct.pack('<II', len(binary), 0x004E4942) + binary
        w(path, struct.pack('<III', 0x46546C67, 2, 12 + len(body)) + body)


def cube_split_normals():
    """A unit cube as exporters write it: 4 vertices per face, each with the face's normal and uv."""
    g = Gltf()
    faces = [((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
             ((0, 1, 0), (0, 0, 1), (1, 0, 0)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
             ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (0, 1, 0), (1, 0, 0))]
    pos, nrm, uv, idx = [], [], [], []
    for n, a, b in faces:
        base = len(pos)
        for i, j in ((0, 0), (1, 0), (1, 1), (0, 1)):
            pos.append(tuple(0.5 * n[k] + (i - 0.5) * a[k] + (j - 0.5) * b[k] for k in range(3)))
            nrm.append(n)
            uv.append((i, j))
        idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    attrs = {'POSITION': g.accessor(pos, 3, minmax=True), 'NORMAL': g.accessor(nrm, 3), 'TEXCOORD_0': g.accessor(uv, 2)}
    g.node(mesh=g.mesh([{'attributes': attrs, 'indices': g.accessor(idx, 1, USHORT)}], 'cube'))
    g.gltf('gltf/cube_split_normals.gltf')


def sphere_smooth():
    """A UV sphere with smooth normals, split at its uv seam and poles (as exporters write it),
    u32 indices, colours as normalized unsigned bytes; a .glb."""
    g = Gltf()
    rings, segments = 8, 12
    pos, nrm, uv, col, idx = [], [], [], [], []
    for i in range(rings + 1):
        for j in range(segments + 1):
            if i == 0 or i == rings:
                p = (0.0, 0.0, 1.0 if i == 0 else -1.0)
            else:
                t, f = math.pi * i / rings, 2 * math.pi * (j % segments) / segments
                p = (math.sin(t) * math.cos(f), math.sin(t) * math.sin(f), math.cos(t))
            pos.append(p)
            nrm.append(p)
            uv.append((j / segments, i / rings))
            col.append((255, 128 + 10 * i, 20 * j, 255))
    for i in range(rings):
        for j in range(segments):
            a, b = i * (segments + 1) + j, (i + 1) * (segments + 1) + j
            if i != 0:
                idx += [a, b, a + 1]
            if i != rings - 1:
                idx += [a + 1, b, b + 1]
    attrs = {'POSITION': g.accessor(pos, 3, minmax=True), 'NORMAL': g.accessor(nrm, 3), 'TEXCOORD_0': g.accessor(uv, 2),
             'COLOR_0': g.accessor(col, 4, UBYTE, normalized=True)}
    g.node(mesh=g.mesh([{'attributes': attrs, 'indices': g.accessor(idx, 1, UINT)}], 'sphere'))
    g.glb('gltf/sphere_smooth.glb')


def strip_and_fan():
    """Two bands as one non-indexed TRIANGLE_STRIP (joined by degenerate triangles), a disk as an indexed
    TRIANGLE_FAN (u8 indices) and a quad as TRIANGLES with u16 texcoords, one mesh each."""
    g = Gltf()
    band = []
    for i in range(6):
        band += [(float(i), 0.0, 0.0), (float(i), 1.0, 0.1 * i)]
    second = [(float(i), 2.0, 0.0) for i in range(4)] + [(float(i), 3.0, 0.0) for i in range(4)]
    second = [second[k // 2 + 4 * (k % 2)] for k in range(8)]
    band += [band[-1], second[0]] + second  # the joint repeats the last and the next vertex
    strip = g.mesh([{'attributes': {'POSITION': g.accessor(band, 3, minmax=True)}, 'mode': 5}], 'band')
    ring = [(0.0, 0.0, 0.3)] + [(math.cos(2 * math.pi * k / 8), math.sin(2 * math.pi * k / 8), 0.0) for k in range(8)]
    ring = [(x + 10.0, y, z) for x, y, z in ring]
    fan = g.mesh([{'attributes': {'POSITION': g.accessor(ring, 3, minmax=True)},
                   'indices': g.accessor([0, 1, 2, 3, 4, 5, 6, 7, 8, 1], 1, UBYTE), 'mode': 6}], 'disk')
    quad = [(0.0, 5.0, 0.0), (1.0, 5.0, 0.0), (1.0, 6.0, 0.0), (0.0, 6.0, 0.0)]
    tex = [(0, 0), (65535, 0), (65535, 65535), (0, 65535)]
    tris = g.mesh([{'attributes': {'POSITION': g.accessor(quad, 3, minmax=True),
                                   'TEXCOORD_0': g.accessor(tex, 2, USHORT, normalized=True)},
                    'indices': g.accessor([0, 1, 2, 0, 2, 3], 1, USHORT)}], 'quad')
    for m in (strip, fan, tris):
        g.node(mesh=m)
    g.gltf('gltf/strip_fan.gltf')


def tetrahedron(g):
    pos = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
    idx = [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]
    return g.mesh([{'attributes': {'POSITION': g.accessor(pos, 3, minmax=True)}, 'indices': g.accessor(idx, 1, USHORT)}],
                  'tetrahedron')


def node_transforms():
    """One tetrahedron, instanced by a TRS node, by its child (a matrix), and by a mirrored node
    (scale -1 in x: its triangles must be reversed to stay outward)."""
    g = Gltf()
    m = tetrahedron(g)
    child = g.node(root=False, mesh=m, matrix=[2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 5, 1])
    half = math.sqrt(0.5)
    g.node(mesh=m, translation=[10, 0, 0], rotation=[0, 0, half, half], scale=[1, 1, 1], children=[child])
    g.node(mesh=m, translation=[-10, 0, 0], scale=[-1, 1, 1])
    g.gltf('gltf/node_transforms.gltf')


def sparse_positions():
    """A flat 3 x 3 grid whose centre a sparse accessor lifts to z = 0.5 (the base has a buffer
    view), and a second one whose base is all zeros (no buffer view) but for the sparse values."""
    g = Gltf()
    grid = [(float(i % 3), float(i // 3), 0.0) for i in range(9)]
    idx = []
    for r in range(2):
        for c in range(2):
            a = 3 * r + c
            idx += [a, a + 1, a + 4, a, a + 4, a + 3]
    base = g.accessor(grid, 3, minmax=True)
    g.doc['accessors'][base]['sparse'] = {'count': 1,
                                          'indices': {'bufferView': g.view(struct.pack('<B', 4)), 'componentType': UBYTE},
                                          'values': {'bufferView': g.view(struct.pack('<3f', 1, 1, 0.5))}}
    tri = g.accessor([0, 1, 2], 1, USHORT)
    zeros = {'componentType': FLOAT, 'count': 3, 'type': 'VEC3', 'min': [0, 0, 0], 'max': [1, 1, 0],
             'sparse': {'count': 2, 'indices': {'bufferView': g.view(struct.pack('<2H', 1, 2)), 'componentType': USHORT},
                        'values': {'bufferView': g.view(struct.pack('<6f', 1, 0, 0, 0, 1, 0))}}}
    g.doc['accessors'].append(zeros)
    zeros = len(g.doc['accessors']) - 1
    g.node(mesh=g.mesh([{'attributes': {'POSITION': base}, 'indices': g.accessor(idx, 1, USHORT)}], 'lifted'))
    g.node(mesh=g.mesh([{'attributes': {'POSITION': zeros}, 'indices': tri}], 'zeros'), translation=[0, 0, 3])
    g.gltf('gltf/sparse.gltf')


def external_buffer():
    g = Gltf()
    tetrahedron(g)
    g.node(mesh=0)
    g.gltf('gltf/external_buffer.gltf', uri='external%5Fbuffer.bin')


def points_lines():
    """A POINTS, a LINES and a TRIANGLES primitive: the first two are skipped with a warning."""
    g = Gltf()
    p = g.accessor([(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)], 3, minmax=True)
    g.node(mesh=g.mesh([{'attributes': {'POSITION': p}, 'mode': 0}, {'attributes': {'POSITION': p}, 'mode': 1,
                                                                      'indices': g.accessor([0, 1, 1, 2], 1, UBYTE)},
                        {'attributes': {'POSITION': p}, 'mode': 4}], 'mixed'))
    g.gltf('gltf/points_lines_triangle.gltf')
    g2 = Gltf()
    p = g2.accessor([(0.0, 0.0, 0.0), (1.0, 0.0, 0.0)], 3, minmax=True)
    g2.node(mesh=g2.mesh([{'attributes': {'POSITION': p}, 'mode': 1}]))
    g2.gltf('gltf/lines_only.gltf')


def gltf_defects():
    """Each rejected with a message naming the accessor, primitive or buffer."""
    def quad(g, ctype=FLOAT, positions=None):
        pos = positions or [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (1.0, 1.0, 0.0), (0.0, 1.0, 0.0)]
        return g.accessor(pos, 3, ctype)

    g = Gltf()
    g.node(mesh=g.mesh([{'attributes': {'POSITION': quad(g)}, 'indices': g.accessor([0, 1, 2, 0, 2, 9], 1, UBYTE)}]))
    g.gltf('gltf/bad_index.gltf')
    g = Gltf()
    g.node(mesh=g.mesh([{'attributes': {'POSITION': quad(g, positions=[(0.0, 0.0, 0.0), (1.0, float('nan'), 0.0),
                                                                          (1.0, 1.0, 0.0), (0.0, 1.0, 0.0)])}}]))
    g.doc['meshes'][0]['primitives'][0]['indices'] = g.accessor([0, 1, 2], 1, UBYTE)
    g.gltf('gltf/nan_position.gltf')
    g = Gltf()
    g.node(mesh=g.mesh([{'attributes': {'POSITION': g.accessor([(0, 0, 0), (1, 0, 0), (0, 1, 0)], 3, USHORT)}}]))
    g.gltf('gltf/wrong_component_type.gltf')
    g = Gltf()
    g.node(mesh=g.mesh([{'attributes': {'POSITION': quad(g)}}]))
    g.doc['accessors'][0]['count'] = 6  # 72 bytes from a 48-byte view
    g.gltf('gltf/short_view.gltf')
    g = Gltf()
    g.node(mesh=g.mesh([{'attributes': {'POSITION': quad(g)}}]))
    g.doc['accessors'][0]['count'] = 3
    g.gltf('gltf/missing_buffer.gltf', uri='missing.bin')
    os.remove(os.path.join(HERE, 'gltf/missing.bin'))
    g.doc['buffers'][0]['uri'] = 'https://example.invalid/mesh.bin'
    w('gltf/bad_uri.gltf', json.dumps(g.doc, indent=1) + '\n')
    g.doc['buffers'][0]['uri'] = 'data:application/octet-stream;base64,AAAA'
    w('gltf/short_buffer.gltf', json.dumps(g.doc, indent=1) + '\n')
    g = Gltf()
    tetrahedron(g)
    g.node(mesh=0)
    g.doc['extensionsRequired'] = g.doc['extensionsUsed'] = ['KHR_draco_mesh_compression']
    g.gltf('gltf/draco_required.gltf')
    g = Gltf()
    tetrahedron(g)
    leaf = g.node(root=False, mesh=0)
    g.node(children=[leaf])
    g.node(children=[leaf])
    g.gltf('gltf/node_twice.gltf')


def gltf_zero_normal():
    """A tetrahedron with one zero NORMAL (exporters write these): repaired, or rejected with --strict."""
    g = Gltf()
    pos = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
    centre = (0.25, 0.25, 0.25)
    nrm = [tuple((p[k] - centre[k]) / math.dist(p, centre) for k in range(3)) for p in pos[:3]] + [(0.0, 0.0, 0.0)]
    g.node(mesh=g.mesh([{'attributes': {'POSITION': g.accessor(pos, 3, minmax=True), 'NORMAL': g.accessor(nrm, 3)},
                         'indices': g.accessor([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3], 1, USHORT)}]))
    g.gltf('gltf/zero_normal.gltf')


# ---------------------------------------------------------------- STL

TETRA = [((0, 0, 0), (0, 1, 0), (1, 0, 0)), ((0, 0, 0), (1, 0, 0), (0, 0, 1)),
         ((0, 0, 0), (0, 0, 1), (0, 1, 0)), ((1, 0, 0), (0, 1, 0), (0, 0, 1))]


def stl_binary(facets, header=b'binary STL'):
    out = header.ljust(80, b' ')[:80] + struct.pack('<I', len(facets))
    for f in facets:
        out += struct.pack('<3f', 0, 0, 0) + b''.join(struct.pack('<3f', *p) for p in f) + struct.pack('<H', 0)
    return out


def stl_files():
    w('stl/binary_solid_header.stl', stl_binary(TETRA, b'solid tetrahedron (binary, despite the word)'))
    text = 'solid tetra\r\n'
    for f in TETRA:
        text += ' facet normal 0 0 0\r\n  outer loop\r\n' + ''.join('   vertex %g %g %g\r\n' % p for p in f)
        text += '  endloop\r\n endfacet\r\n'
    w('stl/ascii_crlf.stl', text + 'endsolid tetra\r\n')
    w('stl/truncated_binary.stl', stl_binary(TETRA)[:-20])
    w('stl/nan_vertex.stl', 'solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 nan 0\nvertex 0 1 0\n'
                            'endloop\nendfacet\nendsolid x\n')
    w('stl/empty_solid.stl', 'solid nothing\nendsolid nothing\n')


# ---------------------------------------------------------------- repair cases (OBJ, PLY)

OCTA_V = "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
OCTA_F = ["1 3 5", "3 2 5", "2 4 5", "4 1 5", "3 1 6", "2 3 6", "4 2 6", "1 4 6"]


def octa(faces):
    return OCTA_V + ''.join('f %s\n' % f for f in faces)


def repair_files():
    w('repair/duplicate_faces.obj', octa(OCTA_F + ["1 3 5", "5 3 1"]))  # the same, and reversed
    w("repair/flipped.obj", octa(["5 3 1"] + OCTA_F[1:5] + ["6 3 2"] + OCTA_F[6:]))
    # a bowtie: two squares of a grid meeting at one vertex only
    w('repair/bowtie.obj', "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 1 0\nv 2 2 0\nv 1 2 0\n"
                           "f 1 2 3\nf 1 3 4\nf 3 5 6\nf 3 6 7\n")
    # a closed octahedron with a fin on edge 1-3: three faces on one edge
    w('repair/nonmanifold_edge.obj', octa(OCTA_F) + "v 2 2 0\nf 1 3 7\n")
    # a cap (vertex 5 on the edge 1-2 of a square's boundary): collapses into a corner
    w('repair/zero_area_collapse.obj', "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\nv 1 0 0\n"
                                       "f 1 2 3\nf 1 3 4\nf 2 1 5\n")
    # a cap whose shortest edge is interior between two boundary vertices: no collapse (it would
    # pinch the boundary); a hole instead, which leaves a bowtie at vertex 1
    w('repair/zero_area_hole.obj', "v 0 0 0\nv 2 0 0\nv 0.5 1 0\nv 1 -1 0\nv 0.5 0 0\n"
                                   "f 1 5 3\nf 1 2 5\nf 2 1 4\n")
    w('repair/zero_normal.obj', octa_normals(zero=True))
    w('repair/nan_normal.obj', octa_normals(nan=True))
    w('repair/unreferenced.obj', octa(OCTA_F) + "v 5 5 5\nv 6 6 6\n")
    # exported quads whose vertices are written once per face, 1e-9 apart
    text = ""
    for r in range(3):
        for c in range(3):
            for dx, dy in ((0, 0), (1, 0), (1, 1), (0, 1)):
                text += "v %.12f %.12f 0\n" % (c + dx + 1e-9 * (r + 2 * c), r + dy)
    for q in range(9):
        text += "f %d %d %d %d\n" % (4 * q + 1, 4 * q + 2, 4 * q + 3, 4 * q + 4)
    w('repair/near_duplicate_vertices.obj', text)
    w('repair/moebius.obj', moebius())
    w('repair/concave_polygon.obj', "v 0 0 0\nv 3 0 0\nv 3 1 0\nv 1 1 0\nv 1 3 0\nv 0 3 0\nf 2 3 4 5 6 1\n")
    w('repair/line_face.obj', "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\n")
    w('repair/created_by_header.ply', "ply\nformat ascii 1.0\nCreated by Blender3D 247 - www.blender.org\n"
                                      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                      "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    # a cube with one smoothing group per face and no normals: its 12 edges are hard
    cube = ''.join('v %d %d %d\n' % (x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1))
    quads = ["1 2 4 3", "5 7 8 6", "1 5 6 2", "3 4 8 7", "1 3 7 5", "2 6 8 4"]
    w('repair/smoothing_groups.obj', cube + ''.join('s %d\nf %s\n' % (i + 1, q) for i, q in enumerate(quads)))
    # the same cube with split normals (one vn per face), as OBJ exporters write hard edges
    normals = ["-1 0 0", "1 0 0", "0 -1 0", "0 1 0", "0 0 -1", "0 0 1"]
    w('repair/cube_split_normals.obj', cube + ''.join('vn %s\n' % n for n in normals) +
      ''.join('f %s\n' % ' '.join('%s//%d' % (v, i + 1) for v in q.split()) for i, q in enumerate(quads)))


def octa_normals(zero=False, nan=False):
    """The octahedron with one normal per vertex (the vertex's direction); one of them bad."""
    text = OCTA_V
    for k, line in enumerate(OCTA_V.splitlines()):
        n = line[2:]
        if k == 4 and zero:
            n = "0 0 0"
        if k == 4 and nan:
            n = "nan 0 1"
        text += "vn %s\n" % n
    return text + ''.join('f %s\n' % ' '.join('%s//%s' % (v, v) for v in f.split()) for f in OCTA_F)


def moebius():
    n = 12
    text = ""
    for i in range(n):
        t = 2 * math.pi * i / n
        for s in (-0.3, 0.3):
            r = 1 + s * math.cos(t / 2)
            text += "v %.9f %.9f %.9f\n" % (r * math.cos(t), r * math.sin(t), s * math.sin(t / 2))
    for i in range(n):
        a, b = 2 * i + 1, 2 * i + 2
        c, d = (2 * i + 3, 2 * i + 4) if i + 1 < n else (2, 1)  # the half twist: the far side swaps
        text += "f %d %d %d\nf %d %d %d\n" % (a, c, b, b, c, d)
    return text


if __name__ == '__main__':
    cube_split_normals()
    sphere_smooth()
    strip_and_fan()
    node_transforms()
    sparse_positions()
    external_buffer()
    points_lines()
    gltf_defects()
    gltf_zero_normal()
    stl_files()
    repair_files()
