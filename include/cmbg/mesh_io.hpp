// mesh_io.hpp — reading and writing triangle meshes (TriangleMesh, brep.hpp)
// in the formats mesh tools open: Wavefront OBJ, OFF, PLY (ascii, binary
// little-endian; big-endian is read too), STL (binary written; ascii and
// binary read).
//
// Writers are deterministic (same mesh, same bytes) and chosen by file
// extension in write_mesh_file (.obj .off .ply .stl, any letter case). Text
// formats print the shortest decimal that reads back to the same double and
// PLY stores doubles, so OBJ, OFF and PLY round-trip exactly; STL stores
// 32-bit floats (coordinates rounded to the nearest float; write_mesh_file
// refuses coordinates beyond the float range) and no shared vertices.
//
// Readers never crash on garbage and never allocate from a declared count
// without bounding it by the input size; every error names the file and the
// line (text) or the byte offset (binary, in the message). Polygons with
// more than three corners are split into a fan of triangles from their
// first corner; faces with fewer than three corners are errors. STL
// vertices are merged when their coordinates are exactly equal (-0 == +0),
// numbered in order of first appearance. Non-finite coordinates and
// out-of-range indices are errors.
#pragma once

#include <string>
#include <string_view>

#include "cmbg/brep.hpp"
#include "cmbg/status.hpp"

namespace cmbg {

enum class MeshFormat { Obj, Off, Ply, Stl };

/// Largest vertex or face count a mesh file may declare (larger is LimitExceeded).
inline constexpr long long kMaxMeshCount = (1LL << 32) - 2;

struct MeshWriteOptions {
    bool ply_ascii = false;  ///< PLY as text instead of binary little-endian
};

/// The format named by a path's extension, or an Unsupported error.
[[nodiscard]] Result<MeshFormat> mesh_format_for_path(const std::string& path);

/// Wavefront OBJ text ("v x y z", "f i j k", 1-based).
[[nodiscard]] std::string write_obj(const TriangleMesh& mesh);
/// OFF text.
[[nodiscard]] std::string write_off(const TriangleMesh& mesh);
/// PLY with double coordinates and uint indices, binary little-endian or ascii.
[[nodiscard]] std::string write_ply(const TriangleMesh& mesh, bool ascii = false);
/// Binary STL (float32, one facet per triangle, unit normals from the corners).
/// Every index must be in range (write_mesh_file checks; here it is asserted).
[[nodiscard]] std::string write_stl(const TriangleMesh& mesh);
/// The bytes of mesh in the given format.
[[nodiscard]] std::string write_mesh(const TriangleMesh& mesh, MeshFormat format,
                                     const MeshWriteOptions& options = {});
/// Writes mesh to path in the format of its extension.
[[nodiscard]] Error write_mesh_file(const std::string& path, const TriangleMesh& mesh,
                                    const MeshWriteOptions& options = {});

/// Parses OBJ text (v and f statements; other standard statements ignored).
[[nodiscard]] Result<TriangleMesh> read_obj(std::string_view text, const std::string& file = "");
/// Parses OFF text (also COFF/NOFF/CNOFF: per-vertex extras are skipped).
[[nodiscard]] Result<TriangleMesh> read_off(std::string_view text, const std::string& file = "");
/// Parses PLY (ascii, binary_little_endian, binary_big_endian); only the
/// vertex x, y, z and the face vertex_indices (or vertex_index) are kept.
[[nodiscard]] Result<TriangleMesh> read_ply(std::string_view data, const std::string& file = "");
/// Parses STL, binary or ascii (decided by the size a binary file must have).
[[nodiscard]] Result<TriangleMesh> read_stl(std::string_view data, const std::string& file = "");
/// Parses data in the given format.
[[nodiscard]] Result<TriangleMesh> read_mesh(std::string_view data, MeshFormat format,
                                             const std::string& file = "");
/// Reads a mesh file in the format of its extension.
[[nodiscard]] Result<TriangleMesh> read_mesh_file(const std::string& path);

/// Merges vertices of exactly equal coordinates (-0 == +0) into the
/// lowest-indexed one; survivors keep their order, triangles are renumbered
/// (out-of-range indices are left as they are). Returns how many vertices
/// were removed. The indexed readers (OBJ, OFF, PLY) keep the file's
/// vertices as they are, because coincident copies can be meaningful (the
/// pipeline's own output splits pinched vertices into copies at the same
/// point); call this for meshes from other tools (`cmbg compare` does it
/// for the truth mesh). O(V log V + F).
[[nodiscard]] std::uint32_t merge_coincident_vertices(TriangleMesh& mesh);

}  // namespace cmbg
