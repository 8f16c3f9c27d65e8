// tinygltf's JSON values (extras, extension objects) as nlohmann JSON, and
// number text for the attributes the glTF loader keeps. Internal to
// engine/models.
#pragma once

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <string>

namespace vedute::models::gltf {

using OrderedJson = nlohmann::ordered_json;

OrderedJson toJson(const tinygltf::Value& v);

// A JSON value as attribute text: a string's characters, else compact JSON.
std::string jsonText(const OrderedJson& v);

// `v`'s member `key`; a null value when `v` is no object or lacks it
// (tinygltf's Get(key) asserts the value is an object).
const tinygltf::Value& member(const tinygltf::Value& v, const char* key);

// The double nearest the shortest decimal that reads back as `f`, so a
// float32 0.1 prints as 0.1, not 0.10000000149011612.
double shortestFloat(float f);

}  // namespace vedute::models::gltf
