#include "dxf_shapes.h"

#include <dl_creationadapter.h>
#include <dl_dxf.h>

#include <sstream>
#include <vector>

namespace haulpath::dxf {

namespace {

// What dxflib made of one polyline's or circle's groups.
struct DxfShape {
    bool polyline = false;
    bool circle = false;
    int flags = 0;
    struct Vertex {
        double x_m, y_m, bulge;
    };
    std::vector<Vertex> vertices;
    double centre_x_m = 0.0, centre_y_m = 0.0, radius_m = 0.0;
    double extrusion[3] = {0.0, 0.0, 1.0};
};

class ShapeAdapter : public DL_CreationAdapter {
public:
    DxfShape shape;

    void addPolyline(const DL_PolylineData& data) override {
        shape = DxfShape{};
        shape.polyline = true;
        shape.flags = data.flags;
        getExtrusion()->getDirection(shape.extrusion);
    }
    void addVertex(const DL_VertexData& data) override {
        if (shape.polyline) shape.vertices.push_back({data.x, data.y, data.bulge});
    }
    void addCircle(const DL_CircleData& data) override {
        shape = DxfShape{};
        shape.circle = true;
        shape.centre_x_m = data.cx;
        shape.centre_y_m = data.cy;
        shape.radius_m = data.radius;
        getExtrusion()->getDirection(shape.extrusion);
    }
};

}  // namespace

// Hands one polyline's or circle's groups to dxflib, and makes a curve
// of what it reads.
Drawn shape_drawn(const CadSource& source, const std::string& problem, const std::string& groups) {
    Drawn failed;
    failed.kind = Drawn::Kind::Problem;
    failed.source = source;
    if (!problem.empty()) {
        failed.problem = problem;
        return failed;
    }
    ShapeAdapter adapter;
    DL_Dxf dxf;
    // The EOF group makes dxflib finish the entity before it.
    std::istringstream stream(groups + "0\nEOF\n");
    try {
        dxf.in(stream, &adapter);
    } catch (const std::exception& error) {
        failed.problem = std::string("cannot be read: ") + error.what();
        return failed;
    }
    const DxfShape& shape = adapter.shape;
    if (!shape.polyline && !shape.circle) {
        failed.problem = "cannot be read";
        return failed;
    }
    // Polyline flags: 1 closed, 8 a 3D polyline (world coordinates), 16 a
    // polygon mesh, 64 a polyface mesh.
    if (shape.polyline && (shape.flags & (16 | 64))) {
        failed.problem = "a mesh, not an outline";
        return failed;
    }
    const bool world = shape.polyline && (shape.flags & 8);
    // Entities are drawn in their own plane; one seen from below (extrusion
    // 0, 0, -1, as a mirrored entity is stored) has x the other way.
    if (!world && !in_plan(shape.extrusion)) {
        failed.problem = not_in_plan(shape.extrusion);
        return failed;
    }
    Drawn made;
    if (shape.circle) {
        made = circle_drawn(source, {shape.centre_x_m, shape.centre_y_m}, shape.radius_m);
    } else {
        std::vector<PolylineVertex> vertices;
        // A 3D polyline has no arcs, and its heights are left out.
        for (const DxfShape::Vertex& v : shape.vertices) vertices.push_back({{v.x_m, v.y_m}, world ? 0.0 : v.bulge});
        made = polyline_drawn(source, std::move(vertices), shape.flags & 1);
    }
    if (made.kind == Drawn::Kind::Curve && !world && shape.extrusion[2] < 0.0)
        made.curve = placed(made.curve, Placement::mirror_x());
    return made;
}

}  // namespace haulpath::dxf
