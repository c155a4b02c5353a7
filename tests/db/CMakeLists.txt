autocolor_test(db_test
  SOURCES store_test.cpp migration_test.cpp open_test.cpp crash_test.cpp exchange_test.cpp codec_test.cpp
  DEPS autocolor::store SQLiteCpp)
