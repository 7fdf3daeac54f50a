shadekit_gtest(lint_tests SOURCES lint_rules_test.cpp lint_report_test.cpp lint_es100_test.cpp LIBS shadekit_core)
