// Unit tests of the XYZ / extended XYZ index (src/io/XYZIndex), free of VTK and MPI: frames,
// species in order of first appearance, Properties= columns, a tilted Lattice= and its bounding
// box, Time= as times; damaged files (columns that change, a cut last frame, junk after the last
// frame) and what the pass says about them; values, and the packed index.
#include "XYZIndex.h"

#include "TextTestFiles.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace paraviz;
using paraviz_test::LineThroughIndex;

namespace
{
std::string WriteFile(const std::string& name, const std::string& text)
{
  return paraviz_test::WriteTextFile("xyzindex_" + name, text);
}

/// A frame of `atoms` atoms "El x y z" (Si, then O), after `comment`.
std::string XYZFrame(int atoms, const std::string& comment, const std::string& extra = "")
{
  std::string text = std::to_string(atoms) + "\n" + comment + "\n";
  for (int i = 0; i < atoms; ++i)
  {
    text += std::string(i % 2 ? "O" : "Si") + " " + std::to_string(i) + " 1 2" + extra + "\n";
  }
  return text;
}
} // namespace

TEST(XYZIndex, PlainFramesAndSpecies)
{
  const std::string text = XYZFrame(3, "first") + XYZFrame(1500, "second");
  const std::string path = WriteFile("plain.xyz", text);
  std::vector<xyz::Frame> frames;
  xyz::SpeciesTable species;
  xyz::IndexMessages messages;
  ASSERT_TRUE(xyz::IndexXYZ(path, frames, species, messages)) << messages.Error;
  EXPECT_EQ(messages.BytesRead, static_cast<long long>(text.size()));
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(species.Symbols, (std::vector<std::string>{ "Si", "O" }));
  EXPECT_EQ(species.Type.at("O"), 2);
  EXPECT_EQ(frames[1].CountLine, 6);
  EXPECT_EQ(frames[1].Comment, "second");
  EXPECT_FALSE(frames[1].Extended);
  EXPECT_EQ(frames[1].TokensPerLine, 4);
  EXPECT_EQ(frames[1].Atoms.GetFirstLine(), 8);
  EXPECT_EQ(LineThroughIndex(path, frames[1].Atoms, 1025), "1033: O 1025 1 2");
  EXPECT_EQ(xyz::TimesOf(frames), (std::vector<double>{ 0, 1 }));
}

TEST(XYZIndex, ExtendedPropertiesLatticeAndTime)
{
  const std::string comment = "Lattice=\"10 0 0 2 20 0 0 0 30\" "
                              "Properties=species:S:1:pos:R:3:vel:R:3 Time=";
  const std::string text =
    XYZFrame(4, comment + "0.5", " 0 0 1") + XYZFrame(4, comment + "1.5", " 0 0 1");
  const std::string path = WriteFile("extended.xyz", text);
  std::vector<xyz::Frame> frames;
  xyz::SpeciesTable species;
  xyz::IndexMessages messages;
  ASSERT_TRUE(xyz::IndexXYZ(path, frames, species, messages)) << messages.Error;
  ASSERT_EQ(frames.size(), 2u);
  const xyz::Frame& f = frames[0];
  EXPECT_TRUE(f.Extended);
  EXPECT_EQ(f.TokensPerLine, 7);
  ASSERT_EQ(f.Properties.size(), 3u);
  EXPECT_EQ(f.Properties[0].Role, xyz::Property::Species);
  EXPECT_EQ(f.Properties[1].Role, xyz::Property::Positions);
  EXPECT_EQ(f.Properties[2].Name, "vel");
  EXPECT_EQ(f.Properties[2].FirstToken, 4);
  EXPECT_TRUE(f.HaveLattice);
  EXPECT_DOUBLE_EQ(f.Domain[1], 12); // x from 0 to 10 + 2 (the second vector's x)
  EXPECT_DOUBLE_EQ(f.Domain[5], 30);
  EXPECT_EQ(xyz::TimesOf(frames), (std::vector<double>{ 0.5, 1.5 }));
  std::swap(frames[0].Time, frames[1].Time);
  EXPECT_EQ(xyz::TimesOf(frames), (std::vector<double>{ 0, 1 })); // not increasing: indices

  text::Packer packer;
  xyz::TransferIndex(packer, frames, species);
  text::Unpacker unpacker(packer.Data);
  std::vector<xyz::Frame> copy;
  xyz::SpeciesTable copySpecies;
  xyz::TransferIndex(unpacker, copy, copySpecies);
  ASSERT_TRUE(unpacker.Ok());
  ASSERT_EQ(copy.size(), 2u);
  EXPECT_EQ(copySpecies.Symbols, species.Symbols);
  EXPECT_EQ(copy[1].Properties.size(), 3u);
  EXPECT_EQ(copy[1].Properties[2].Role, xyz::Property::Numeric);
  EXPECT_DOUBLE_EQ(copy[0].Lattice[3], 2);
  EXPECT_EQ(LineThroughIndex(path, copy[1].Atoms, 3), LineThroughIndex(path, frames[1].Atoms, 3));
}

TEST(XYZIndex, DamagedFilesAreNamedByLine)
{
  struct Case
  {
    const char* Name;
    std::string Text;
    std::string Said; // in the error, a warning or the frame's error
    size_t Frames;
  };
  std::string columns = XYZFrame(3, "c") + XYZFrame(3, "d");
  columns.replace(columns.find("O 1 1 2"), 7, "O 1 1 2 9"); // line 4: five columns, not four
  std::string cut = XYZFrame(3, "a") + XYZFrame(3, "b");
  cut.resize(cut.size() - 9);
  const std::vector<Case> cases = {
    { "columns.xyz", columns, ":4: expected 4 columns", 2 },
    { "cut.xyz", cut, ":10: unexpected end of file after 2 of 3 atom lines", 1 },
    { "junk.xyz", XYZFrame(3, "a") + "junk here\n", ":6: skipped the end of the file", 1 },
  };
  for (const Case& k : cases)
  {
    const std::string path = WriteFile(k.Name, k.Text);
    std::vector<xyz::Frame> frames;
    xyz::SpeciesTable species;
    xyz::IndexMessages messages;
    xyz::IndexXYZ(path, frames, species, messages);
    std::string said = messages.Error + messages.Warning;
    for (const auto& f : frames)
    {
      said += f.Error;
    }
    EXPECT_NE(said.find(k.Said), std::string::npos) << k.Name << ": " << said;
    EXPECT_EQ(frames.size(), k.Frames) << k.Name;
  }
}

TEST(XYZIndex, Values)
{
  double d = 0;
  long long i = 0;
  const char* expected = nullptr;
  const std::string r = "1.5e2", n = "42", l = "T", bad = "x";
  EXPECT_TRUE(xyz::ParseValue({ r.data(), r.size() }, 'R', d, i, expected));
  EXPECT_DOUBLE_EQ(d, 150);
  EXPECT_TRUE(xyz::ParseValue({ n.data(), n.size() }, 'I', d, i, expected));
  EXPECT_EQ(i, 42);
  EXPECT_TRUE(xyz::ParseValue({ l.data(), l.size() }, 'L', d, i, expected));
  EXPECT_DOUBLE_EQ(d, 1);
  EXPECT_FALSE(xyz::ParseValue({ bad.data(), bad.size() }, 'I', d, i, expected));
  EXPECT_STREQ(expected, "an integer");
}
