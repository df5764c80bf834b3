#pragma once
// ASCII DXF drawings composed by the tests themselves, group by group, as CAD
// programs write them: R2000 LWPOLYLINEs (bulges in group 42) and R12
// POLYLINE / VERTEX / SEQEND sequences, CIRCLEs, LINEs, handles in group 5.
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
    // `header` groups go in a HEADER section ("9\n$INSUNITS\n70\n6\n").
    explicit DxfDrawing(const std::string& header = "") {
        if (!header.empty()) text_ += "0\nSECTION\n2\nHEADER\n" + header + "0\nENDSEC\n";
        text_ += "0\nSECTION\n2\nENTITIES\n";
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

    static std::string number(double value) {
        char buffer[40];
        std::snprintf(buffer, sizeof buffer, "%.17g", value);
        return buffer;
    }

private:
    std::string text_;
};

}  // namespace haulpath::test
