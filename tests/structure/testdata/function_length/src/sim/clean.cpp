// Planted for the function-length test: nothing here may be flagged.
#include <cstdint>
#include <string>

namespace planted {

// 80 lines: exactly the limit
int atTheLimit(int value) {
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  return value;
}

// 79 lines; the lambda and the blocks inside count as part of it
int justUnder(int value) {
  auto twice = [](int x) {
    const int doubled = 2 * x;
    return doubled;
  };
  if (value > 0) {
    value = twice(value);
  }
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  value = value * 3 + 1;
  return value;
}

// braces in literals and comments are no scopes: }}}
std::string braces() {
  const std::string text = "}}} {{{";  // }
  const char open = '{';
  /* } */
  const int64_t million = 1'000'000;
  const char* raw = R"x(}})")x";
  return text + open + raw + std::to_string(million);
}

// a struct, an enum and an aggregate, each longer than 80 lines, are no functions
struct Settings {
  int field0 = 0;
  int field1 = 1;
  int field2 = 2;
  int field3 = 3;
  int field4 = 4;
  int field5 = 5;
  int field6 = 6;
  int field7 = 7;
  int field8 = 8;
  int field9 = 9;
  int field10 = 10;
  int field11 = 11;
  int field12 = 12;
  int field13 = 13;
  int field14 = 14;
  int field15 = 15;
  int field16 = 16;
  int field17 = 17;
  int field18 = 18;
  int field19 = 19;
  int field20 = 20;
  int field21 = 21;
  int field22 = 22;
  int field23 = 23;
  int field24 = 24;
  int field25 = 25;
  int field26 = 26;
  int field27 = 27;
  int field28 = 28;
  int field29 = 29;
  int field30 = 30;
  int field31 = 31;
  int field32 = 32;
  int field33 = 33;
  int field34 = 34;
  int field35 = 35;
  int field36 = 36;
  int field37 = 37;
  int field38 = 38;
  int field39 = 39;
  int field40 = 40;
  int field41 = 41;
  int field42 = 42;
  int field43 = 43;
  int field44 = 44;
  int field45 = 45;
  int field46 = 46;
  int field47 = 47;
  int field48 = 48;
  int field49 = 49;
  int field50 = 50;
  int field51 = 51;
  int field52 = 52;
  int field53 = 53;
  int field54 = 54;
  int field55 = 55;
  int field56 = 56;
  int field57 = 57;
  int field58 = 58;
  int field59 = 59;
  int field60 = 60;
  int field61 = 61;
  int field62 = 62;
  int field63 = 63;
  int field64 = 64;
  int field65 = 65;
  int field66 = 66;
  int field67 = 67;
  int field68 = 68;
  int field69 = 69;
  int field70 = 70;
  int field71 = 71;
  int field72 = 72;
  int field73 = 73;
  int field74 = 74;
  int field75 = 75;
  int field76 = 76;
  int field77 = 77;
  int field78 = 78;
  int field79 = 79;
  int field80 = 80;
  int field81 = 81;
  int field82 = 82;
  int field83 = 83;
  int field84 = 84;
  int field85 = 85;
  int field86 = 86;
  int field87 = 87;
  int sum() const { return field0 + field1; }
};

enum class Channel {
  kChannel0,
  kChannel1,
  kChannel2,
  kChannel3,
  kChannel4,
  kChannel5,
  kChannel6,
  kChannel7,
  kChannel8,
  kChannel9,
  kChannel10,
  kChannel11,
  kChannel12,
  kChannel13,
  kChannel14,
  kChannel15,
  kChannel16,
  kChannel17,
  kChannel18,
  kChannel19,
  kChannel20,
  kChannel21,
  kChannel22,
  kChannel23,
  kChannel24,
  kChannel25,
  kChannel26,
  kChannel27,
  kChannel28,
  kChannel29,
  kChannel30,
  kChannel31,
  kChannel32,
  kChannel33,
  kChannel34,
  kChannel35,
  kChannel36,
  kChannel37,
  kChannel38,
  kChannel39,
  kChannel40,
  kChannel41,
  kChannel42,
  kChannel43,
  kChannel44,
  kChannel45,
  kChannel46,
  kChannel47,
  kChannel48,
  kChannel49,
  kChannel50,
  kChannel51,
  kChannel52,
  kChannel53,
  kChannel54,
  kChannel55,
  kChannel56,
  kChannel57,
  kChannel58,
  kChannel59,
  kChannel60,
  kChannel61,
  kChannel62,
  kChannel63,
  kChannel64,
  kChannel65,
  kChannel66,
  kChannel67,
  kChannel68,
  kChannel69,
  kChannel70,
  kChannel71,
  kChannel72,
  kChannel73,
  kChannel74,
  kChannel75,
  kChannel76,
  kChannel77,
  kChannel78,
  kChannel79,
  kChannel80,
  kChannel81,
  kChannel82,
  kChannel83,
  kChannel84,
  kChannel85,
  kChannel86,
  kChannel87,
};

struct Row {
  const char* text;
  int value;
};

const Row kTable[] = {
    {"a table row that is long enough to stand on a line of its own", 0},
    {"a table row that is long enough to stand on a line of its own", 1},
    {"a table row that is long enough to stand on a line of its own", 2},
    {"a table row that is long enough to stand on a line of its own", 3},
    {"a table row that is long enough to stand on a line of its own", 4},
    {"a table row that is long enough to stand on a line of its own", 5},
    {"a table row that is long enough to stand on a line of its own", 6},
    {"a table row that is long enough to stand on a line of its own", 7},
    {"a table row that is long enough to stand on a line of its own", 8},
    {"a table row that is long enough to stand on a line of its own", 9},
    {"a table row that is long enough to stand on a line of its own", 10},
    {"a table row that is long enough to stand on a line of its own", 11},
    {"a table row that is long enough to stand on a line of its own", 12},
    {"a table row that is long enough to stand on a line of its own", 13},
    {"a table row that is long enough to stand on a line of its own", 14},
    {"a table row that is long enough to stand on a line of its own", 15},
    {"a table row that is long enough to stand on a line of its own", 16},
    {"a table row that is long enough to stand on a line of its own", 17},
    {"a table row that is long enough to stand on a line of its own", 18},
    {"a table row that is long enough to stand on a line of its own", 19},
    {"a table row that is long enough to stand on a line of its own", 20},
    {"a table row that is long enough to stand on a line of its own", 21},
    {"a table row that is long enough to stand on a line of its own", 22},
    {"a table row that is long enough to stand on a line of its own", 23},
    {"a table row that is long enough to stand on a line of its own", 24},
    {"a table row that is long enough to stand on a line of its own", 25},
    {"a table row that is long enough to stand on a line of its own", 26},
    {"a table row that is long enough to stand on a line of its own", 27},
    {"a table row that is long enough to stand on a line of its own", 28},
    {"a table row that is long enough to stand on a line of its own", 29},
    {"a table row that is long enough to stand on a line of its own", 30},
    {"a table row that is long enough to stand on a line of its own", 31},
    {"a table row that is long enough to stand on a line of its own", 32},
    {"a table row that is long enough to stand on a line of its own", 33},
    {"a table row that is long enough to stand on a line of its own", 34},
    {"a table row that is long enough to stand on a line of its own", 35},
    {"a table row that is long enough to stand on a line of its own", 36},
    {"a table row that is long enough to stand on a line of its own", 37},
    {"a table row that is long enough to stand on a line of its own", 38},
    {"a table row that is long enough to stand on a line of its own", 39},
    {"a table row that is long enough to stand on a line of its own", 40},
    {"a table row that is long enough to stand on a line of its own", 41},
    {"a table row that is long enough to stand on a line of its own", 42},
    {"a table row that is long enough to stand on a line of its own", 43},
    {"a table row that is long enough to stand on a line of its own", 44},
    {"a table row that is long enough to stand on a line of its own", 45},
    {"a table row that is long enough to stand on a line of its own", 46},
    {"a table row that is long enough to stand on a line of its own", 47},
    {"a table row that is long enough to stand on a line of its own", 48},
    {"a table row that is long enough to stand on a line of its own", 49},
    {"a table row that is long enough to stand on a line of its own", 50},
    {"a table row that is long enough to stand on a line of its own", 51},
    {"a table row that is long enough to stand on a line of its own", 52},
    {"a table row that is long enough to stand on a line of its own", 53},
    {"a table row that is long enough to stand on a line of its own", 54},
    {"a table row that is long enough to stand on a line of its own", 55},
    {"a table row that is long enough to stand on a line of its own", 56},
    {"a table row that is long enough to stand on a line of its own", 57},
    {"a table row that is long enough to stand on a line of its own", 58},
    {"a table row that is long enough to stand on a line of its own", 59},
    {"a table row that is long enough to stand on a line of its own", 60},
    {"a table row that is long enough to stand on a line of its own", 61},
    {"a table row that is long enough to stand on a line of its own", 62},
    {"a table row that is long enough to stand on a line of its own", 63},
    {"a table row that is long enough to stand on a line of its own", 64},
    {"a table row that is long enough to stand on a line of its own", 65},
    {"a table row that is long enough to stand on a line of its own", 66},
    {"a table row that is long enough to stand on a line of its own", 67},
    {"a table row that is long enough to stand on a line of its own", 68},
    {"a table row that is long enough to stand on a line of its own", 69},
    {"a table row that is long enough to stand on a line of its own", 70},
    {"a table row that is long enough to stand on a line of its own", 71},
    {"a table row that is long enough to stand on a line of its own", 72},
    {"a table row that is long enough to stand on a line of its own", 73},
    {"a table row that is long enough to stand on a line of its own", 74},
    {"a table row that is long enough to stand on a line of its own", 75},
    {"a table row that is long enough to stand on a line of its own", 76},
    {"a table row that is long enough to stand on a line of its own", 77},
    {"a table row that is long enough to stand on a line of its own", 78},
    {"a table row that is long enough to stand on a line of its own", 79},
    {"a table row that is long enough to stand on a line of its own", 80},
    {"a table row that is long enough to stand on a line of its own", 81},
    {"a table row that is long enough to stand on a line of its own", 82},
    {"a table row that is long enough to stand on a line of its own", 83},
    {"a table row that is long enough to stand on a line of its own", 84},
    {"a table row that is long enough to stand on a line of its own", 85},
    {"a table row that is long enough to stand on a line of its own", 86},
    {"a table row that is long enough to stand on a line of its own", 87},
};

class Counter {
 public:
  explicit Counter(int start);

 private:
  int count_;
  int step_;
};

// a constructor with an initialiser list
Counter::Counter(int start) : count_(start), step_{1} {
  count_ += step_;
}

}  // namespace planted

// an extern "C" block longer than 80 lines holds short functions
extern "C" {
int planted_value0() {
  return 0;
}
int planted_value1() {
  return 1;
}
int planted_value2() {
  return 2;
}
int planted_value3() {
  return 3;
}
int planted_value4() {
  return 4;
}
int planted_value5() {
  return 5;
}
int planted_value6() {
  return 6;
}
int planted_value7() {
  return 7;
}
int planted_value8() {
  return 8;
}
int planted_value9() {
  return 9;
}
int planted_value10() {
  return 10;
}
int planted_value11() {
  return 11;
}
int planted_value12() {
  return 12;
}
int planted_value13() {
  return 13;
}
int planted_value14() {
  return 14;
}
int planted_value15() {
  return 15;
}
int planted_value16() {
  return 16;
}
int planted_value17() {
  return 17;
}
int planted_value18() {
  return 18;
}
int planted_value19() {
  return 19;
}
int planted_value20() {
  return 20;
}
int planted_value21() {
  return 21;
}
int planted_value22() {
  return 22;
}
int planted_value23() {
  return 23;
}
int planted_value24() {
  return 24;
}
int planted_value25() {
  return 25;
}
int planted_value26() {
  return 26;
}
int planted_value27() {
  return 27;
}
int planted_value28() {
  return 28;
}
int planted_value29() {
  return 29;
}
}

// a brace in a macro is no scope
#define PLANTED_OPEN_BLOCK {
