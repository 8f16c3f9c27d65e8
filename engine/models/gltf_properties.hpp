// What the glTF loader keeps of each object (LoadedModel::attributes): the
// node and mesh names, the node's "extras" (each member of an object as
// "extras.<key>"), and for a feature of EXT_mesh_features its id and every
// property of its row in the EXT_structural_metadata property table.
//
// Properties are read as the schema's class says (schema given inline;
// "schemaUri" is not fetched): SCALAR, VECn and MATn of every component
// type (normalized integers scaled to [0, 1] / [-1, 1]; offset and scale,
// the table's over the class's, applied to normalized and float values),
// BOOLEAN (bit-packed), STRING, ENUM (by name; an unknown value as its
// number), each also as a fixed-length (count) or variable-length array
// (arrayOffsets: element indices, or string indices for STRING). A value
// equal to the property's noData shows its default, else "(no data)".
// Text: a string or enum name as it is, other values as compact JSON
// ("12.5", "[1,2,3]", "[\"a\",\"b\"]"); matrices as their column-major
// component list. A property that cannot be read (malformed schema, views
// out of range) is skipped, a value out of its views is "(unreadable)":
// both are counted for one warning, never an error. Arrays show their
// first 1024 elements, then "..."; a model reads 2^26 elements at most.
// Internal to engine/models.
#pragma once

#include "models/gltf_accessors.hpp"
#include "models/gltf_scene.hpp"
#include "models/object_attributes.hpp"

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vedute::models::gltf {

class FeatureProperties {
public:
    FeatureProperties(const tinygltf::Model& m, const Accessors& acc) : m_(m), acc_(acc) {}

    // Begins the next object of `out`: `in`'s node and mesh names and node
    // extras; with feature != kNoFeature its id and its row of `table`.
    void append(const Instance& in, uint32_t feature, int table, ObjectAttributes& out);
    // Properties skipped and values unreadable, for the warning.
    uint64_t unreadable() const { return unreadable_; }

private:
    struct Span {
        const uint8_t* data = nullptr;
        uint64_t size = 0;
    };
    struct Column {
        std::string name, type, componentType;
        int components = 1, componentBytes = 0;
        bool array = false, normalized = false;
        uint64_t count = 0;  // fixed array length; 0: variable
        nlohmann::ordered_json offset, scale, noData, defaultValue;
        std::map<int64_t, std::string> enumNames;
        Span values, arrayOffsets, stringOffsets;
        int arrayOffsetBytes = 4, stringOffsetBytes = 4;
    };
    struct Table {
        std::string name;
        uint64_t count = 0;
        std::vector<Column> columns;
    };

    const Table& table(int index);
    bool column(const tinygltf::Value& schema, const tinygltf::Value& def, const tinygltf::Value& prop,
                Column& col) const;
    Span view(const tinygltf::Value& prop, const char* key, const std::string& where) const;
    // The value of `col` for `row`; false when it lies outside its views.
    bool value(const Column& col, uint64_t row, nlohmann::ordered_json& out) const;
    bool element(const Column& col, uint64_t e, uint64_t k, nlohmann::ordered_json& out) const;
    bool number(const Column& col, uint64_t index, uint64_t k, int c, nlohmann::ordered_json& out) const;
    const std::vector<std::pair<std::string, std::string>>& extrasOf(int node);

    const tinygltf::Model& m_;
    const Accessors& acc_;
    std::map<int, Table> tables_;
    uint64_t unreadable_ = 0;
    mutable uint64_t reads_ = 0;        // elements read so far (a budget: see the .cpp)
    mutable uint64_t bytesCopied_ = 0;  // string bytes read so far (a budget too)
    std::map<int, std::vector<std::pair<std::string, std::string>>> extras_;  // by node
};

}  // namespace vedute::models::gltf
