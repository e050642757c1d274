// reconstruct_report.cpp — the pipeline report as JSON (reconstruct.hpp).
#include "cmbg/reconstruct.hpp"
#include "cmbg/repair.hpp"
#include "json_writer.hpp"

namespace cmbg {

std::string to_json(const ReconstructReport& r) {
    detail::JsonWriter j;
    j.begin_object();
    j.key("input_repairs").begin_array();
    for (const Repair& rep : r.input_repairs) {
        j.begin_object();
        const char* kind = repair_kind_name(rep.kind);
        j.field("kind", kind).field("slice", rep.where.slice).field("contour", rep.where.contour);
        j.field("vertex", rep.where.vertex).field("line", static_cast<std::int64_t>(rep.where.line));
        j.field("message", rep.message).end_object();
    }
    j.end_array();
    j.field("resampled_points", r.resampled_points);
    j.key("slices").begin_array();
    for (const ConformStats& c : r.conform) {
        j.begin_object().field("input_vertices", c.input_vertices);
        j.field("steiner_delaunay", c.steiner_delaunay).field("steiner_gabriel", c.steiner_gabriel);
        j.field("interior_points", c.interior_points);
        j.field("subsegments", c.subsegments).field("gabriel_subsegments", c.gabriel_subsegments);
        j.end_object();
    }
    j.end_array();
    j.key("slabs").begin_array();
    for (const SlabReport& s : r.slabs) {
        j.begin_object().field("lower_slice", s.lower).field("upper_slice", s.lower + 1);
        j.field("bg_calls", s.bg_calls).field("cap_calls", s.cap_calls);
        j.key("calls").begin_array();
        for (const SurfacingCall& c : s.mapping.calls) {
            j.begin_object().key("lower").array(c.lower).key("upper").array(c.upper);
            j.field("group", c.group).end_object();
        }
        j.end_array();
        j.key("events").begin_array();
        for (const TopoEvent& e : s.mapping.events) {
            j.begin_object().field("kind", event_kind_name(e.kind)).field("handle", event_handle(e.kind));
            j.key("lower").array(e.lower).key("upper").array(e.upper).end_object();
        }
        j.end_array();
        j.field("tetrahedra", s.tetrahedra).field("lateral_triangles", s.lateral_triangles);
        j.field("cap_triangles", s.cap_triangles).field("bridges", s.bridges);
        j.key("removed").begin_object().field("outside", s.removed_outside);
        j.field("non_solid", s.removed_non_solid).field("no_t12", s.removed_no_t12);
        j.field("pinch", s.removed_pinch).end_object();
        j.field("crossing_pairs", s.crossing_pairs);
        j.field("contact_pairs", s.contact_pairs).field("contact_edges", s.contact_edges);
        j.key("merges").begin_array();
        for (const CallMerge& m : s.merges) {
            j.begin_object().key("calls").array(m.calls).key("lower").array(m.lower);
            j.key("upper").array(m.upper).end_object();
        }
        j.end_array();
        j.field("slab_check", s.slab_check).field("seconds", s.seconds).end_object();
    }
    j.end_array();
    j.field("cancelled_caps", r.cancelled_caps);
    j.field("flat_triangles", r.flat_triangles);
    j.key("pinch_repairs").begin_object().field("edges_split", r.pinch_repairs.edges_split);
    j.field("edges_unpaired", r.pinch_repairs.edges_unpaired);
    j.field("vertices_split", r.pinch_repairs.vertices_split).end_object();
    j.key("mesh").raw(to_json(r.mesh));
    j.key("seconds").begin_object().field("prepare", r.seconds_prepare);
    j.field("slabs", r.seconds_slabs).field("assemble", r.seconds_assemble);
    j.field("check", r.seconds_check).end_object();
    j.end_object();
    return j.take();
}

}  // namespace cmbg
