#pragma once
// A document with a face (format 9): the v8 fixture plus a head whose mouth and eyes have emotion
// channels of their own (smile on the mouth, squint on the eyes and brows), a drawn smile at the
// front, a generated smile at the three-quarter view, an emotion group and a key of a degree.
#include "core/doc/document.hpp"

namespace ink::test {

/// The face model of formatNineDocument() (id "m960").
DocumentModel faceModel();
/// Everything format 9 added (the v9 example).
Document formatNineDocument();

}  // namespace ink::test
