// The verdict of one validator on one program variant.
#pragma once

namespace sk {

enum class Check { Pass, Fail, Skipped };

inline const char* check_name(Check c) {
  switch (c) {
    case Check::Pass: return "pass";
    case Check::Fail: return "FAIL";
    case Check::Skipped: return "skip";
  }
  return "?";
}

}  // namespace sk
