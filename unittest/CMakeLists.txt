find_package(GTest REQUIRED)

add_executable(test_contact_law test_contact_law.cpp)
target_include_directories(test_contact_law PRIVATE ${EXADEM_PKG_DIR})
target_link_libraries(test_contact_law PRIVATE GTest::gtest_main)
add_test(NAME contact_law COMMAND test_contact_law)

# shape library: linked from the LAMMPS library, which carries it
add_executable(test_shapes test_shapes.cpp)
target_include_directories(test_shapes PRIVATE ${EXADEM_PKG_DIR})
target_link_libraries(test_shapes PRIVATE lammps GTest::gtest_main)
add_test(NAME shapes COMMAND test_shapes WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
