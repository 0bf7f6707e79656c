#include "ibis/io/csv.h"

#include <gtest/gtest.h>

#include <sstream>

namespace ibis::io {
namespace {

using Fields = std::vector<std::string>;

TEST(Csv, QuotesOnlyWhatMustBeQuoted) {
  EXPECT_EQ(csvField("plain"), "plain");
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvQuoted("x"), "\"x\"");
  EXPECT_EQ(csvRecord({"1", "noise(sigma_m=0.5,p=1)", ""}), "1,\"noise(sigma_m=0.5,p=1)\",");
}

TEST(Csv, SplitHonoursQuotes) {
  EXPECT_EQ(splitCsvRecord("1,\"a,b\",\"q\"\"q\",,x"), (Fields{"1", "a,b", "q\"q", "", "x"}));
  EXPECT_EQ(splitCsvRecord(""), (Fields{""}));
  EXPECT_EQ(splitCsvRecord("a,b\r"), (Fields{"a", "b"}));
}

TEST(Csv, ReaderRoundTripsTheWriter) {
  const Fields row{"x,y", "line\nbreak", "\"", "7"};
  std::istringstream in("h1,h2,h3,h4\n" + csvRecord(row) + "\n");
  CsvReader r(in);
  Fields f;
  ASSERT_TRUE(r.next(f));
  EXPECT_EQ(f.size(), 4u);
  ASSERT_TRUE(r.next(f));
  EXPECT_EQ(f, row);
  EXPECT_EQ(r.line(), 2);
  EXPECT_TRUE(r.complete());
  EXPECT_FALSE(r.next(f));
}

TEST(Csv, ReaderFlagsATornLastRecord) {
  std::istringstream in("a,b\n1,2\n3,");
  CsvReader r(in);
  Fields f;
  ASSERT_TRUE(r.next(f));
  ASSERT_TRUE(r.next(f));
  EXPECT_TRUE(r.complete());
  EXPECT_EQ(r.endOfLastComplete(), 8);  // "a,b\n1,2\n"
  ASSERT_TRUE(r.next(f));
  EXPECT_FALSE(r.complete());
  EXPECT_EQ(r.endOfLastComplete(), 8);
}

}  // namespace
}  // namespace ibis::io
