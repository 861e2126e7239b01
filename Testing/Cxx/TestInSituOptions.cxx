// The in situ driver's command line and the split of a LAMMPS input (src/insitu/InSituOptions.h).
#include "InSituOptions.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace insitu = paraviz::insitu;

namespace
{
std::string ParseArgs(std::vector<const char*> args, insitu::Options& o)
{
  args.insert(args.begin(), "paraviz-lammps");
  return insitu::Parse(static_cast<int>(args.size()), args.data(), o);
}
} // namespace

TEST(InSituOptions, ParsesTheDriversOptionsAndHandsTheRestToLAMMPS)
{
  insitu::Options o;
  const std::string e =
    ParseArgs({ "-in",  "in.melt", "-catalyst",   "s.py",      "-every", "25",     "-var", "n",
                "4",    "-radius", "1:0.5,2:0.4", "-elements", "3:Cu",   "-log",   "none", "-var",
                "list", "a",       "b",           "-echo",     "screen", "-nocite" },
              o);
  ASSERT_EQ(e, "");
  EXPECT_EQ(o.Input, "in.melt");
  EXPECT_EQ(o.Script, "s.py");
  EXPECT_EQ(o.Every, 25);
  EXPECT_EQ(o.TypeRadii, "1:0.5 2:0.4");
  EXPECT_EQ(o.TypeElements, "3:Cu");
  EXPECT_EQ(o.LAMMPSArgs,
            (std::vector<std::string>{ "-var", "n", "4", "-log", "none", "-var", "list", "a", "b",
                                       "-echo", "screen", "-nocite" }));
}

TEST(InSituOptions, RefusesWhatCannotRun)
{
  // A fresh Options each time: what one call set must not satisfy the next.
  const auto parse = [](std::vector<const char*> args)
  {
    insitu::Options o;
    return ParseArgs(std::move(args), o);
  };
  EXPECT_NE(parse({ "-in", "x", "-catalyst", "s.py", "-every", "0" }).find("-every"),
            std::string::npos);
  EXPECT_NE(parse({ "-in", "x", "-catalyst", "s.py", "-every", "ten" }), "");
  EXPECT_NE(parse({ "-catalyst", "s.py" }).find("-in"), std::string::npos);
  EXPECT_NE(parse({ "-in", "x" }).find("-catalyst"), std::string::npos);
  EXPECT_NE(parse({ "-in", "x", "-catalyst", "s.py", "-var", "n" }), "");
  EXPECT_NE(parse({ "-in", "x", "-catalyst", "s.py", "stray" }), "");
  EXPECT_NE(parse({ "-in", "x", "-catalyst", "s.py", "-radius-scale", "-1" }), "");
  EXPECT_NE(parse({ "-in" }), "");
  insitu::Options help;
  EXPECT_EQ(ParseArgs({ "-h" }, help), "");
  EXPECT_TRUE(help.Help);
}

TEST(InSituOptions, TypeRadiiComeFromRadiusThenElementThenTheDefault)
{
  insitu::Options o;
  ASSERT_EQ(ParseArgs({ "-in", "x", "-catalyst", "s", "-radius", "2:0.7", "-elements", "1:Cu,2:Zr",
                        "-radius-scale", "2" },
                      o),
            "");
  std::vector<double> r;
  ASSERT_EQ(insitu::TypeRadiusTable(o, 3, r), "");
  ASSERT_EQ(r.size(), 4u);
  EXPECT_DOUBLE_EQ(r[1], 2 * 1.32); // Cu's covalent radius
  EXPECT_DOUBLE_EQ(r[2], 2 * 0.7);  // -radius wins over Zr
  EXPECT_DOUBLE_EQ(r[3], 2 * insitu::DefaultRadius);
  insitu::Options bad;
  ParseArgs({ "-in", "x", "-catalyst", "s", "-elements", "1:Xx" }, bad);
  const std::string e = insitu::TypeRadiusTable(bad, 1, r);
  EXPECT_NE(e.find("-elements"), std::string::npos) << e;
}

TEST(InSituOptions, CommandsJoinContinuationsAndDropComments)
{
  const std::string text = "# a comment\n"
                           "units lj\n"
                           "\n"
                           "region box block 0 10 &\n"
                           "   0 10 0 10   # trailing comment\n"
                           "print \"a # is not a comment here\"\n"
                           "run 100\n";
  const auto c = insitu::Commands(text);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].Word, "units");
  EXPECT_EQ(c[0].Line, 2);
  EXPECT_EQ(c[1].Word, "region");
  EXPECT_EQ(c[1].Line, 4);
  EXPECT_EQ(c[1].Lines, 2);
  EXPECT_EQ(c[1].Text, "region box block 0 10     0 10 0 10");
  EXPECT_EQ(c[2].Text, "print \"a # is not a comment here\"");
  EXPECT_EQ(c[3].Word, "run");
  EXPECT_EQ(c[3].Line, 7);
  EXPECT_TRUE(insitu::NeedsTheFix("run"));
  EXPECT_TRUE(insitu::NeedsTheFix("label"));
  EXPECT_TRUE(insitu::NeedsTheFix("include"));
  EXPECT_FALSE(insitu::NeedsTheFix("pair_style"));
  EXPECT_FALSE(insitu::NeedsTheFix("dump"));
}

TEST(InSituOptions, TheFixGoesInAtTheFirstFlowCommandOnceTheBoxExists)
{
  EXPECT_FALSE(insitu::SplitBefore("pair_style", false));
  EXPECT_FALSE(insitu::SplitBefore("pair_style", true));
  EXPECT_FALSE(insitu::SplitBefore("if", false)); // if "${restart}" then "read_restart ..."
  EXPECT_FALSE(insitu::SplitBefore("include", false));
  EXPECT_TRUE(insitu::SplitBefore("if", true));
  EXPECT_TRUE(insitu::SplitBefore("include", true));
  EXPECT_TRUE(insitu::SplitBefore("run", true));
  EXPECT_TRUE(insitu::SplitBefore("label", true));
  EXPECT_TRUE(insitu::SplitBefore("label", false)); // a loop before the box: said to the user
}

TEST(InSituOptions, TheRemainderKeepsTheLineNumbers)
{
  const std::string text = "a\nb\nlabel loop\nrun 1\njump SELF loop\n";
  EXPECT_EQ(insitu::RemainderFrom(text, 3), "\n\nlabel loop\nrun 1\njump SELF loop\n");
}
