#pragma once
// A document with gaseous phenomena (format 10): the v9 fixture plus a smoke puff (an ordinary
// model with an age channel), a foam blob and a phenomenon whose rest extreme and age extreme
// hold its two boundaries and its acceleration curve, every setting of its spec away from its
// default and on the file's grids, and an instance of it.
#include "core/doc/document.hpp"

namespace ink::test {

/// The phenomenon model of formatTenDocument() (id "m980"), listing "m975" (the puff) as a
/// component and speedline and "m976" (foam) after physics.
DocumentModel phenomenonModel();
/// Everything format 10 added (the v10 example).
Document formatTenDocument();

}  // namespace ink::test
