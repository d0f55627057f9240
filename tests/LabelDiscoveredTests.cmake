# SPDX-License-Identifier: GPL-2.0-or-later
# Included by ctest right after the cases gtest_discover_tests found (tests/CMakeLists.txt appends
# it to TEST_INCLUDE_FILES): each case gets the labels of every rule its name matches. Expects
# label_cases (the discovered names) and label_rules_file (one rule "LABEL,LABEL... REGEX" a line).
file(STRINGS "${label_rules_file}" label_rules)
foreach(label_case IN LISTS label_cases)
  set(labels "")
  foreach(rule IN LISTS label_rules)
    string(REGEX MATCH "^([^ ]+) (.+)$" rule "${rule}")
    string(REPLACE "," ";" rule_labels "${CMAKE_MATCH_1}")  # before MATCHES resets CMAKE_MATCH_1
    if(label_case MATCHES "${CMAKE_MATCH_2}")
      list(APPEND labels ${rule_labels})
    endif()
  endforeach()
  if(labels)
    list(REMOVE_DUPLICATES labels)
    set_tests_properties("${label_case}" PROPERTIES LABELS "${labels}")
  endif()
endforeach()
