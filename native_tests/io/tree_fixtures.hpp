#pragma once
// A document with trees (format 8): the v7 fixture with its first model made a foliage element
// of the tree repository, a tree model grown from the bush preset (open values, every setting
// away from its default, its assignment made for the repository), an instance of it and keys
// of its look.
#include "core/doc/document.hpp"

namespace ink::test {

/// The tree model of treeDocument() (id "m900").
DocumentModel treeModelOfBush();
/// Everything format 8 added (the v8 example).
Document formatEightDocument();

}  // namespace ink::test
