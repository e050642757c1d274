// Tests of the mesh readers and writers: exact round trips through every
// format, deterministic bytes, the tolerated dialects (polygons, OBJ index
// forms, PLY property layouts and endianness, ascii STL), every malformed
// input with its line or byte, and no crash on mutated or random bytes.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <unistd.h>

#include "cmbg/brep.hpp"
#include "cmbg/mesh_io.hpp"
#include "test_brep_factories.hpp"

using namespace cmbg;
using namespace testmesh;

namespace {

/// Same triangles corner by corner in coordinates (vertex numbering may differ).
bool same_geometry(const TriangleMesh& a, const TriangleMesh& b) {
    if (a.triangles.size() != b.triangles.size()) return false;
    for (std::size_t t = 0; t < a.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            if (!(a.vertices[a.triangles[t][k]] == b.vertices[b.triangles[t][k]])) return false;
    return true;
}

/// A torus with awkward doubles (no short decimal form) and a -0 and tiny values.
TriangleMesh awkward_mesh() {
    TriangleMesh m = torus(9, 5, 2.0 / 3.0, 0.1);
    m.vertices[0].x = -0.0;
    m.vertices[1].y = 1e-300;
    m.vertices[2].z = -123456789.123456789e200;
    return m;
}

/// Snaps coordinates to multiples of 2^-10 (exact doubles that a float
/// stores exactly too, so STL round-trips them; no double->float casts,
/// which GCC 12 -O2 was seen to drop in a vectorised loop).
TriangleMesh to_float(TriangleMesh m) {
    for (Point3& p : m.vertices)
        p = {std::round(p.x * 1024) / 1024, std::round(p.y * 1024) / 1024,
             std::round(p.z * 1024) / 1024};
    return m;
}

/// Little-endian bytes of a value.
template <class T>
std::string le(T v) {
    std::string s(sizeof v, '\0');
    std::memcpy(&s[0], &v, sizeof v);
    return s;
}
/// Big-endian bytes of a value.
template <class T>
std::string be(T v) {
    std::string s = le(v);
    return std::string(s.rbegin(), s.rend());
}

struct Bad {
    const char* name;
    MeshFormat format;
    std::string data;
    ErrorCode code;
    long line;               ///< expected line (-1: binary, checked by `byte`)
    std::string in_message;  ///< expected substring of the message
};

}  // namespace

TEST_SUITE("mesh_io") {

TEST_CASE("round trips: OBJ, OFF and PLY reproduce the mesh exactly, STL to float") {
    const TriangleMesh meshes[] = {cube(), octahedron(), double_torus(), awkward_mesh(),
                                   TriangleMesh{}};
    for (const TriangleMesh& m : meshes) {
        const std::string obj = write_obj(m), off = write_off(m);
        const std::string ply_a = write_ply(m, true), ply_b = write_ply(m, false);
        Result<TriangleMesh> r = read_obj(obj);
        REQUIRE_MESSAGE(r.ok(), r.error.to_string());
        CHECK(same_mesh(r.value, m));
        r = read_off(off);
        REQUIRE_MESSAGE(r.ok(), r.error.to_string());
        CHECK(same_mesh(r.value, m));
        r = read_ply(ply_a);
        REQUIRE_MESSAGE(r.ok(), r.error.to_string());
        CHECK(same_mesh(r.value, m));
        r = read_ply(ply_b);
        REQUIRE_MESSAGE(r.ok(), r.error.to_string());
        CHECK(same_mesh(r.value, m));
        // Fixed points and deterministic bytes.
        CHECK(write_obj(read_obj(obj).value) == obj);
        CHECK(write_ply(read_ply(ply_b).value) == ply_b);
        CHECK(ply_b.size() == ply_b.find("end_header\n") + 11 + 24 * m.vertices.size() +
                                  13 * m.triangles.size());

        if (&m == &meshes[3]) {  // beyond float range: STL cannot hold it
            CHECK(write_mesh_file("/tmp/cmbg_never_written.stl", m).code == ErrorCode::InvalidArgument);
            continue;
        }
        const TriangleMesh f = to_float(m);
        const std::string stl = write_stl(f);
        CHECK(stl.size() == 84 + 50 * f.triangles.size());
        r = read_stl(stl);
        REQUIRE_MESSAGE(r.ok(), r.error.to_string());
        CHECK(same_geometry(r.value, f));
        CHECK(write_stl(r.value) == stl);
    }
    // STL merges the repeated corners back into shared vertices: the topology survives.
    const Result<TriangleMesh> s = read_stl(write_stl(double_torus()));
    REQUIRE(s.ok());
    CHECK(s.value.vertices.size() == double_torus().vertices.size());
    const MeshReport rep = check(s.value);
    CHECK(rep.is_valid_solid());
    CHECK(rep.components.at(0).genus == 2);
}

TEST_CASE("files: the extension picks the format; unknown ones are refused") {
    const std::string base = "/tmp/cmbg_test_mesh_io_" + std::to_string(getpid());
    const TriangleMesh m = to_float(torus(6, 4));
    for (const char* ext : {".obj", ".OFF", ".ply", ".stl"}) {
        const std::string path = base + ext;
        INFO(path);
        const Error e = write_mesh_file(path, m);
        REQUIRE_MESSAGE(e.ok(), e.to_string());
        const Result<TriangleMesh> r = read_mesh_file(path);
        REQUIRE_MESSAGE(r.ok(), r.error.to_string());
        CHECK(same_geometry(r.value, m));
        std::remove(path.c_str());
    }
    MeshWriteOptions ascii;
    ascii.ply_ascii = true;
    REQUIRE(write_mesh_file(base + ".ply", m, ascii).ok());
    const Result<TriangleMesh> r = read_mesh_file(base + ".ply");
    CHECK(same_mesh(r.value, m));
    std::remove((base + ".ply").c_str());

    CHECK(mesh_format_for_path("a.b/mesh").error.code == ErrorCode::Unsupported);
    CHECK(write_mesh_file(base + ".xyz", m).code == ErrorCode::Unsupported);
    const Result<TriangleMesh> missing = read_mesh_file(base + "_missing.obj");
    CHECK(missing.error.code == ErrorCode::Io);
    CHECK(missing.error.to_string().find("_missing.obj") != std::string::npos);
    TriangleMesh bad = m;
    bad.triangles.push_back({0, 1, 999});
    CHECK(write_mesh_file(base + ".stl", bad).code == ErrorCode::InvalidArgument);
}

TEST_CASE("dialects: polygons, OBJ index forms and comments, OFF colours") {
    const Result<TriangleMesh> obj = read_obj(
        "# a square and a triangle\n"
        "mtllib x.mtl\no thing\nv 0 0 0\nv 1 0 0 1.0\nv 1 1 0\nv 0 1 0  # trailing comment\n"
        "vt 0 0\nvn 0 0 1\ng part\ns off\nusemtl red\n"
        "f 1/1/1 2/1/1 3//1 4\n"
        "f -4 -3 -1\n");
    REQUIRE_MESSAGE(obj.ok(), obj.error.to_string());
    CHECK(obj.value.vertices.size() == 4);
    CHECK(obj.value.triangles ==
          std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}, {0, 2, 3}, {0, 1, 3}});

    const Result<TriangleMesh> off = read_off(
        "OFF # header comment\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3 255 0 0\n3 0 1 3\n");
    REQUIRE_MESSAGE(off.ok(), off.error.to_string());
    CHECK(off.value.triangles.size() == 3);
    CHECK(read_off("COFF\n3 1 0\n0 0 0 1 2 3 4\n1 0 0 1 2 3 4\n0 1 0 1 2 3 4\n3 0 1 2\n").ok());
}

TEST_CASE("dialects: PLY with extra properties and elements, float and big-endian data") {
    const std::string ascii =
        "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nelement vertex 3\r\n"
        "property float y\r\nproperty uchar red\r\nproperty float x\r\nproperty double z\r\n"
        "element edge 1\r\nproperty int a\r\nproperty list uchar int b\r\n"
        "element face 1\r\nproperty list uint8 int32 vertex_index\r\nproperty int flags\r\n"
        "end_header\r\n"
        "0 255 0 0\r\n0 0 1.5 0\r\n2 0 0 -1\r\n"
        "7 2 1 2\r\n"
        "3 0 1 2 9\r\n";
    const Result<TriangleMesh> a = read_ply(ascii);
    REQUIRE_MESSAGE(a.ok(), a.error.to_string());
    REQUIRE(a.value.vertices.size() == 3);
    CHECK(a.value.vertices[1].x == 1.5);
    CHECK(a.value.vertices[2].y == 2.0);
    CHECK(a.value.vertices[2].z == -1.0);
    CHECK(a.value.triangles == std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}});

    std::string big =
        "ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty float x\n"
        "property float y\nproperty float z\nelement face 1\n"
        "property list uchar ushort vertex_indices\nend_header\n";
    const float coords[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.25f, 0.5f, -8}};
    for (const auto& p : coords)
        for (float c : p) big += be(c);
    big += '\x04';
    for (std::uint16_t i : {0, 1, 3, 2}) big += be(i);
    const Result<TriangleMesh> b = read_ply(big);
    REQUIRE_MESSAGE(b.ok(), b.error.to_string());
    CHECK(b.value.vertices[3].y == 0.5);
    CHECK(b.value.vertices[3].z == -8.0);
    CHECK(b.value.triangles == std::vector<std::array<std::uint32_t, 3>>{{0, 1, 3}, {0, 3, 2}});
}

TEST_CASE("dialects: ascii STL, any keyword case, several solids, merged corners") {
    const std::string stl =
        "solid one\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
        "   vertex 0 1 0\n  endloop\n endfacet\nendsolid one\n"
        "SOLID two\nFACET NORMAL 0 0 0\nOUTER LOOP\nVERTEX 1 0 0\nVERTEX 1 1 0\nVERTEX -0 1 0\n"
        "ENDLOOP\nENDFACET\nENDSOLID\n";
    const Result<TriangleMesh> r = read_stl(stl);
    REQUIRE_MESSAGE(r.ok(), r.error.to_string());
    CHECK(r.value.vertices.size() == 4);  // (1,0,0) and (0,1,0) == (-0,1,0) are shared
    CHECK(r.value.triangles == std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}, {1, 3, 2}});
}

TEST_CASE("errors: each malformed file names its line (text) or byte (binary)") {
    const std::string ply_head =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\n"
        "property double y\nproperty double z\nelement face 1\n"
        "property list uchar uint vertex_indices\nend_header\n";
    std::string ply_nan = ply_head;
    for (int i = 0; i < 9; ++i) ply_nan += le(i == 4 ? std::nan("") : double(i));
    std::string ply_huge_list = ply_head;
    for (int i = 0; i < 9; ++i) ply_huge_list += le(double(i));
    ply_huge_list += '\xff';
    std::string stl_short(90, 'x');
    std::string stl_count(84 + 50, '\0');
    stl_count[80] = 2;  // declares 2 triangles, holds 1

    const Bad cases[] = {
        {"obj short vertex", MeshFormat::Obj, "v 0 0 0\nv 1 0\n", ErrorCode::Syntax, 2, "three"},
        {"obj bad number", MeshFormat::Obj, "\n\nv 0 x 0\n", ErrorCode::Syntax, 3, "'x'"},
        {"obj nan", MeshFormat::Obj, "v 0 nan 0\n", ErrorCode::NonFinite, 1, "finite"},
        {"obj overflow", MeshFormat::Obj, "v 0 1e999 0\n", ErrorCode::NonFinite, 1, "finite"},
        {"obj two-corner face", MeshFormat::Obj, "v 0 0 0\nv 1 0 0\nf 1 2\n", ErrorCode::Syntax, 3,
         "three"},
        {"obj index zero", MeshFormat::Obj, "v 0 0 0\nf 0 1 1\n", ErrorCode::Syntax, 2, "index"},
        {"obj index past end", MeshFormat::Obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n\nf 1 2 4\n",
         ErrorCode::Syntax, 6, "refers past"},
        {"obj relative before start", MeshFormat::Obj, "v 0 0 0\nf -1 -2 -3\n", ErrorCode::Syntax,
         2, "out of range"},
        {"obj unknown", MeshFormat::Obj, "v 0 0 0\nbogus 1 2\n", ErrorCode::Syntax, 2, "bogus"},
        {"off header", MeshFormat::Off, "PLY\n", ErrorCode::Syntax, 1, "OFF header"},
        {"off empty", MeshFormat::Off, "", ErrorCode::Truncated, 1, "OFF header"},
        {"off counts", MeshFormat::Off, "OFF\n3 x 0\n", ErrorCode::Syntax, 2, "face count"},
        {"off absurd count", MeshFormat::Off, "OFF\n99999999999 1 0\n", ErrorCode::LimitExceeded,
         2, "limit"},
        {"off few vertices", MeshFormat::Off, "OFF\n4 0 0\n0 0 0\n1 0 0\n", ErrorCode::Truncated,
         5, "ends after 2"},
        {"off face index", MeshFormat::Off, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
         ErrorCode::Syntax, 6, "below 3"},
        {"off short face", MeshFormat::Off, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n3 0 1 2\n",
         ErrorCode::Syntax, 6, "end of the line"},
        {"off extra", MeshFormat::Off, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n",
         ErrorCode::CountMismatch, 7, "after"},
        {"ply no magic", MeshFormat::Ply, "plx\n", ErrorCode::Syntax, 1, "'ply'"},
        {"ply no end", MeshFormat::Ply, "ply\nformat ascii 1.0\nelement vertex 0\n",
         ErrorCode::Truncated, 4, "end_header"},
        {"ply bad type", MeshFormat::Ply,
         "ply\nformat ascii 1.0\nelement vertex 1\nproperty real x\nend_header\n",
         ErrorCode::Syntax, 4, "real"},
        {"ply absurd count", MeshFormat::Ply,
         "ply\nformat ascii 1.0\nelement vertex 99999999999999\nend_header\n",
         ErrorCode::LimitExceeded, 3, "limit"},
        {"ply ascii value", MeshFormat::Ply,
         "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
         "property float z\nend_header\n0 0 0\n0 zero 0\n",
         ErrorCode::Syntax, 9, "zero"},
        {"ply ascii fractional index", MeshFormat::Ply,
         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
         "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
         "0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n",
         ErrorCode::Syntax, 13, "integer"},
        {"ply ascii index range", MeshFormat::Ply,
         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
         "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
         "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
         ErrorCode::Syntax, -1, "uses vertex 3"},
        {"ply binary truncated", MeshFormat::Ply, ply_head + le(1.0), ErrorCode::Truncated, -1,
         "at byte " + std::to_string(ply_head.size() + 8)},
        {"ply binary nan", MeshFormat::Ply, ply_nan, ErrorCode::NonFinite, -1,
         "at byte " + std::to_string(ply_head.size() + 32)},
        {"ply huge list", MeshFormat::Ply, ply_huge_list, ErrorCode::Syntax, -1, "larger than"},
        {"stl garbage", MeshFormat::Stl, "hello", ErrorCode::Truncated, -1, "too short"},
        {"stl size", MeshFormat::Stl, stl_count, ErrorCode::CountMismatch, -1, "declares 2"},
        {"stl not ascii", MeshFormat::Stl, stl_short, ErrorCode::CountMismatch, -1, "bytes"},
        {"stl ascii keyword", MeshFormat::Stl,
         "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
         "endfacet\n",
         ErrorCode::Syntax, 7, "'endloop'"},
        {"stl ascii number", MeshFormat::Stl,
         "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 z\n",
         ErrorCode::Syntax, 6, "'z'"},
        {"stl ascii unterminated", MeshFormat::Stl, "solid s\n", ErrorCode::Truncated, 2,
         "endsolid"},
    };
    for (const Bad& c : cases) {
        INFO(std::string(c.name));
        const Result<TriangleMesh> r = read_mesh(c.data, c.format, "in.mesh");
        REQUIRE_FALSE(r.ok());
        CHECK(r.error.code == c.code);
        CHECK(r.error.where.line == c.line);
        CHECK(r.error.where.file == "in.mesh");
        INFO(r.error.to_string());
        CHECK(r.error.message.find(c.in_message) != std::string::npos);
    }
}

TEST_CASE("robustness: mutated and truncated files never crash the readers") {
    const TriangleMesh m = to_float(torus(5, 4));
    const std::string files[] = {write_obj(m), write_off(m), write_ply(m, true), write_ply(m, false),
                                 write_stl(m)};
    const MeshFormat formats[] = {MeshFormat::Obj, MeshFormat::Off, MeshFormat::Ply,
                                  MeshFormat::Ply, MeshFormat::Stl};
    std::uint64_t s = 12345;
    auto rnd = [&s]() {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<std::size_t>(s >> 33);
    };
    int errors = 0, oks = 0;
    for (int f = 0; f < 5; ++f) {
        for (int trial = 0; trial < 150; ++trial) {
            std::string d = files[f];
            if (trial % 3 == 0) d.resize(rnd() % d.size());
            const int flips = 1 + static_cast<int>(rnd() % 4);
            for (int k = 0; k < flips && !d.empty(); ++k) {
                const char pool[] = "0123456789 -.\n#/eE\xff\x00";
                d[rnd() % d.size()] = trial % 2 ? pool[rnd() % (sizeof pool - 1)]
                                                : static_cast<char>(rnd() & 0xff);
            }
            const Result<TriangleMesh> r = read_mesh(d, formats[f]);
            if (r.ok()) {
                ++oks;
                for (const auto& t : r.value.triangles)
                    for (std::uint32_t v : t) CHECK(v < r.value.vertices.size());
                (void)check(r.value);  // and the checker copes with whatever was read
            } else {
                ++errors;
                CHECK(!r.error.message.empty());
            }
        }
    }
    CHECK(errors > 100);
    for (int trial = 0; trial < 50; ++trial) {
        std::string junk(rnd() % 300, '\0');
        for (char& c : junk) c = static_cast<char>(rnd() & 0xff);
        for (MeshFormat f : formats) (void)read_mesh(junk, f);
    }
}

}  // TEST_SUITE
