# fracsph_db: a thin RAII layer over the sqlite3 C API (prepared statements only) and the
# campaign schema with its migrations. Knows nothing of scenes or studies.
add_library(fracsph_db STATIC sqlite.cpp schema.cpp fault_seam.cpp)
target_include_directories(fracsph_db PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fracsph_db PUBLIC SQLite::SQLite3 PRIVATE fracsph_warnings)
