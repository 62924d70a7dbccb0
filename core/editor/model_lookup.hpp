#pragma once
// The editor's calls that name a model by id: find it, or refuse with the id.
#include <string>

#include "core/base/result.hpp"
#include "core/doc/document.hpp"
#include "core/doc/model_step.hpp"

namespace ink {

inline const DocumentModel* modelById(const Document& doc, const std::string& id) {
  auto i = modelIndex(doc.models, id);
  return i ? &doc.models[*i] : nullptr;
}

inline Refusal noModel(const std::string& id) { return refuse("no model " + id); }

}  // namespace ink
