# The search layer's parts on their own (src/search; src/DESIGN.md): the branch and
# bound's stack and take_bottom, cusp merging, the singular-set cover and the cache of
# sub-box systems.
thom_add_gtest(test_search_branch_and_bound SOURCES test_branch_and_bound.cpp)
thom_add_gtest(test_search_merge_cusps SOURCES test_merge_cusps.cpp)
thom_add_gtest(test_search_singular_cover SOURCES test_singular_cover.cpp)
thom_add_gtest(test_search_sub_cell SOURCES test_sub_cell.cpp)
