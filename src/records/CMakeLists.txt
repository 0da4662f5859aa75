# the training records: courses, the roster and every attempt, in SQLite (the default, in the
# user's data folder) or on a school's PostgreSQL server through an outbox. Nothing here knows
# the simulation: attempts arrive as records the app fills in.
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
add_library(rcvsim_records STATIC records.cpp sql_record_store.cpp outbox_store.cpp
                                  sqlite_connection.cpp postgres_connection.cpp course.cpp)
target_link_libraries(rcvsim_records PUBLIC rcvsim_core PRIVATE rcvsim_toml PkgConfig::SQLITE3
                      PkgConfig::LIBPQ rcvsim_warnings)
