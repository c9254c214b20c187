# stem: the specimen (packing, tissues, CKS defaults) and the virtual lab tests.
add_library(stemcut_stem STATIC packing.cpp specimen.cpp curve_analysis.cpp bending_test.cpp)
target_link_libraries(stemcut_stem PUBLIC stemcut_sim)
