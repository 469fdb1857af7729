// `nhmd generate --list` says for each case kind whether `nhmd insert` handles it
// (generators/catalog.hpp, InsertSupport); the corpus is the evidence. The row named after a
// case kind (its defaults, `nhmd generate KIND --seed 1`) must exist, come from that kind, and
// carry the label "pending" exactly when the kind says part 3: a pending row passes only if the
// insertion is refused or reported (judge.cpp), a judged one only if every property holds.
#include <gtest/gtest.h>

#include "corpus/manifest.hpp"
#include "generators/catalog.hpp"

namespace nhmd::corpus {
namespace {

TEST(CatalogCorpus, InsertSupportOfEveryCaseKindMatchesItsCorpusRow) {
  int checked = 0;
  for (const gen::Kind& kind : gen::all_kinds()) {
    if (kind.role != gen::Role::insertion_case || kind.name == "volume-case") continue;  // volume-case: random
    const CaseRow row = find_row(NHMD_SOURCE_DIR "/corpus", std::string(kind.name));
    EXPECT_NE(row.provenance.find("nhmd generate " + std::string(kind.name) + " "), std::string::npos)
        << row.id << " is not made by its kind: " << row.provenance;
    const bool part3 = kind.insert == gen::InsertSupport::part3;
    EXPECT_EQ(row.has_label("pending"), part3)
        << kind.name << ": --list says " << (part3 ? "part 3" : "yes") << ", the corpus row's labels are " << row.labels;
    ++checked;
  }
  EXPECT_EQ(checked, 16);  // the paper's six examples and the edge cases
}

}  // namespace
}  // namespace nhmd::corpus
