// Reading back the CSV ascent writes (report/csv_records.h): RFC 4180 as sweep/sweep_csv.cpp
// writes it (a reason with a comma or a quote is quoted, its quotes doubled), and the errors that
// name the line and column of a file that is not such a CSV. Reference: RFC 4180, section 2, and
// the fields written here by hand.
#include <gtest/gtest.h>

#include "base/input_error.h"
#include "report/csv_records.h"

namespace ascent::report {
namespace {

TEST(CsvRecords, QuotedFieldsAndTheirLines) {
  const CsvTable t = parse_csv(
      "case,status,reason\n"
      "1,ok,\n"
      "2,failed,\"ground impact, t = 3 s\"\n"
      "3,failed,\"said \"\"no\"\"\nand a second line\"\r\n"
      "4,ok,\n",
      "s.csv");
  ASSERT_EQ(t.header, (std::vector<std::string>{"case", "status", "reason"}));
  ASSERT_EQ(t.records.size(), 4u);
  EXPECT_EQ(t.records[0].fields[2], "");
  EXPECT_EQ(t.records[1].fields[2], "ground impact, t = 3 s");
  EXPECT_EQ(t.records[2].fields[2], "said \"no\"\nand a second line");
  EXPECT_EQ(t.records[2].line, 4);
  EXPECT_EQ(t.records[3].line, 6);  // the quoted line break counted
  EXPECT_EQ(t.column("reason"), std::size_t{2});
  EXPECT_FALSE(t.column("Reason"));
}

TEST(CsvRecords, EmptyLinesHoldNoRecord) {
  const CsvTable t = parse_csv("a,b\n1,2\n\n3,4\n\n", "s.csv");
  ASSERT_EQ(t.records.size(), 2u);
  EXPECT_EQ(t.records[1].line, 4);
}

TEST(CsvRecords, NoNewlineAtTheEndAndAnEmptyLastField) {
  const CsvTable t = parse_csv("a,b\n1,", "s.csv");
  ASSERT_EQ(t.records.size(), 1u);
  EXPECT_EQ(t.records[0].fields, (std::vector<std::string>{"1", ""}));
}

// `message`: a part of the one-line error ("FILE:LINE:COL: found ..., expected ...").
void expect_error(const std::string& text, int line, const std::string& message) {
  try {
    parse_csv(text, "bad.csv");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "bad.csv");
    EXPECT_EQ(error.line(), line) << error.what();
    EXPECT_NE(std::string(error.what()).find(message), std::string::npos) << error.what();
  }
}

TEST(CsvRecords, ErrorsNameTheLine) {
  expect_error("", 0, "an empty file");
  expect_error("a,b\n1,2\n3\n", 3, "bad.csv:3:1: found 1 field, expected 2");
  expect_error("a,b\n1,\"open\n", 2, "never closes");
  expect_error("a,b\n1,\"x\"y\n", 2, "after a closing quote");
  expect_error("a,a\n", 1, "bad.csv:1:1: found the column 'a' twice");
}

TEST(CsvRecords, NumbersAsFmtWritesThem) {
  EXPECT_EQ(parse_number("-0.007230426590968282"), -0.007230426590968282);
  EXPECT_EQ(parse_number("8.851454291747274e-14"), 8.851454291747274e-14);
  EXPECT_EQ(parse_number("+4"), 4.0);
  EXPECT_FALSE(parse_number(""));
  EXPECT_FALSE(parse_number("ok"));
  EXPECT_FALSE(parse_number("1.5 s"));
  EXPECT_FALSE(parse_number("inf"));
  EXPECT_FALSE(parse_number("nan"));
}

}  // namespace
}  // namespace ascent::report
