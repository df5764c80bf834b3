#pragma once
// ASCII DXF drawings composed by the tests themselves, group by group, as CAD
// programs write them: R2000 LWPOLYLINEs (bulges in group 42) and R12
// POLYLINE / VERTEX / SEQEND sequences, CIRCLEs, LINEs, ARCs, TEXTs, blocks
// and their INSERTs, handles in group 5.
#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace haulpath::test {

struct DxfVertex {
    double x_m = 0.0;
    double y_m = 0.0;
    double bulge = 0.0;
};

class DxfDrawing {
public:
    // `header` groups go in a HEADER section ("9\n$INSUNITS\n70\n6\n"),
    // `blocks` (block() definitions) in a BLOCKS section.
    explicit DxfDrawing(const std::string& header = "", const std::string& blocks = "") {
        if (!header.empty()) text_ += "0\nSECTION\n2\nHEADER\n" + header + "0\nENDSEC\n";
        if (!blocks.empty()) text_ += "0\nSECTION\n2\nBLOCKS\n" + blocks + "0\nENDSEC\n";
        text_ += "0\nSECTION\n2\nENTITIES\n";
    }

    // A block's definition: its base point and its entities, as another
    // drawing's entities (DxfDrawing::entities()).
    static std::string block(const std::string& name, double base_x_m, double base_y_m, const std::string& entities) {
        return "0\nBLOCK\n8\n0\n2\n" + name + "\n70\n0\n10\n" + number(base_x_m) + "\n20\n" + number(base_y_m) +
               "\n30\n0.0\n3\n" + name + "\n" + entities + "0\nENDBLK\n8\n0\n";
    }

    // A reference to block `name` at (x, y), scaled and turned (degrees).
    DxfDrawing& insert(const std::string& layer, const std::string& handle, const std::string& name, double x_m,
                       double y_m, double scale_x = 1.0, double scale_y = 1.0, double rotation_deg = 0.0) {
        text_ += "0\nINSERT\n";
        if (!handle.empty()) text_ += "5\n" + handle + "\n";
        text_ += "8\n" + layer + "\n2\n" + name + "\n10\n" + number(x_m) + "\n20\n" + number(y_m) + "\n30\n0.0\n41\n" +
                 number(scale_x) + "\n42\n" + number(scale_y) + "\n43\n1.0\n50\n" + number(rotation_deg) + "\n";
        return *this;
    }

    // An ARC about (x, y) from one angle to another, counter-clockwise (degrees).
    DxfDrawing& arc(const std::string& layer, const std::string& handle, double x_m, double y_m, double radius_m,
                    double start_deg, double end_deg) {
        text_ += "0\nARC\n";
        if (!handle.empty()) text_ += "5\n" + handle + "\n";
        text_ += "8\n" + layer + "\n10\n" + number(x_m) + "\n20\n" + number(y_m) + "\n30\n0.0\n40\n" + number(radius_m) +
                 "\n50\n" + number(start_deg) + "\n51\n" + number(end_deg) + "\n";
        return *this;
    }

    // A TEXT, which is never an outline.
    DxfDrawing& label(const std::string& layer, const std::string& handle) {
        text_ += "0\nTEXT\n";
        if (!handle.empty()) text_ += "5\n" + handle + "\n";
        text_ += "8\n" + layer + "\n10\n0\n20\n0\n40\n2.5\n1\nTAG\n";
        return *this;
    }

    DxfDrawing& lwpolyline(const std::string& layer, const std::string& handle, const std::vector<DxfVertex>& vertices,
                           bool closed, const std::string& extra = "") {
        text_ += "0\nLWPOLYLINE\n";
        if (!handle.empty()) text_ += "5\n" + handle + "\n";
        text_ += "100\nAcDbEntity\n8\n" + layer + "\n100\nAcDbPolyline\n90\n" + std::to_string(vertices.size()) +
                 "\n70\n" + (closed ? "1" : "0") + "\n" + extra;
        for (const DxfVertex& v : vertices) {
            text_ += "10\n" + number(v.x_m) + "\n20\n" + number(v.y_m) + "\n";
            if (v.bulge != 0.0) text_ += "42\n" + number(v.bulge) + "\n";
        }
        return *this;
    }

    DxfDrawing& polyline(const std::string& layer, const std::string& handle, const std::vector<DxfVertex>& vertices,
                         bool closed) {
        text_ += "0\nPOLYLINE\n";
        if (!handle.empty()) text_ += "5\n" + handle + "\n";
        text_ += "8\n" + layer + "\n66\n1\n10\n0.0\n20\n0.0\n30\n0.0\n70\n" + (closed ? "1" : "0") + "\n";
        for (const DxfVertex& v : vertices) {
            text_ += "0\nVERTEX\n8\n" + layer + "\n10\n" + number(v.x_m) + "\n20\n" + number(v.y_m) + "\n30\n0.0\n";
            if (v.bulge != 0.0) text_ += "42\n" + number(v.bulge) + "\n";
        }
        text_ += "0\nSEQEND\n8\n" + layer + "\n";
        return *this;
    }

    DxfDrawing& circle(const std::string& layer, const std::string& handle, double x_m, double y_m, double radius_m) {
        text_ += "0\nCIRCLE\n";
        if (!handle.empty()) text_ += "5\n" + handle + "\n";
        text_ += "8\n" + layer + "\n10\n" + number(x_m) + "\n20\n" + number(y_m) + "\n30\n0.0\n40\n" + number(radius_m) + "\n";
        return *this;
    }

    DxfDrawing& line(const std::string& layer, const std::string& handle, double x0_m, double y0_m, double x1_m,
                     double y1_m) {
        text_ += "0\nLINE\n";
        if (!handle.empty()) text_ += "5\n" + handle + "\n";
        text_ += "8\n" + layer + "\n10\n" + number(x0_m) + "\n20\n" + number(y0_m) + "\n30\n0.0\n11\n" + number(x1_m) +
                 "\n21\n" + number(y1_m) + "\n31\n0.0\n";
        return *this;
    }

    // Any groups, as written.
    DxfDrawing& raw(const std::string& groups) {
        text_ += groups;
        return *this;
    }

    std::string text() const { return text_ + "0\nENDSEC\n0\nEOF\n"; }
    // The entities alone, for a block's definition.
    std::string entities() const { return text_.substr(text_.find("ENTITIES\n") + 9); }

    static std::string number(double value) {
        char buffer[40];
        std::snprintf(buffer, sizeof buffer, "%.17g", value);
        return buffer;
    }

private:
    std::string text_;
};

}  // namespace haulpath::test
