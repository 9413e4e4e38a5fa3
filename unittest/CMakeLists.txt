find_package(GTest REQUIRED)

add_executable(test_contact_law test_contact_law.cpp)
target_include_directories(test_contact_law PRIVATE ${EXADEM_PKG_DIR})
target_link_libraries(test_contact_law PRIVATE GTest::gtest_main)
add_test(NAME contact_law COMMAND test_contact_law)

add_executable(test_hertz_law test_hertz_law.cpp)
target_include_directories(test_hertz_law PRIVATE ${EXADEM_PKG_DIR})
target_link_libraries(test_hertz_law PRIVATE GTest::gtest_main)
add_test(NAME hertz_law COMMAND test_hertz_law)

# shape library: linked from the LAMMPS library, which carries it
add_executable(test_shapes test_shapes.cpp)
target_include_directories(test_shapes PRIVATE ${EXADEM_PKG_DIR})
target_link_libraries(test_shapes PRIVATE lammps GTest::gtest_main)
add_test(NAME shapes COMMAND test_shapes WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# polyhedron contact geometry against libccd (GJK + EPA)
find_path(CCD_INCLUDE_DIR ccd/ccd.h REQUIRED)
find_library(CCD_LIBRARY ccd REQUIRED)
add_executable(test_polyhedron_geometry test_polyhedron_geometry.cpp)
target_include_directories(test_polyhedron_geometry PRIVATE ${EXADEM_PKG_DIR} ${CCD_INCLUDE_DIR})
target_link_libraries(test_polyhedron_geometry PRIVATE lammps ${CCD_LIBRARY} GTest::gtest_main)
add_test(NAME polyhedron_geometry COMMAND test_polyhedron_geometry WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# candidate feature pairs and their cache against the full feature test
add_executable(test_feature_candidates test_feature_candidates.cpp)
target_include_directories(test_feature_candidates PRIVATE ${EXADEM_PKG_DIR})
target_link_libraries(test_feature_candidates PRIVATE lammps GTest::gtest_main)
add_test(NAME feature_candidates COMMAND test_feature_candidates WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
