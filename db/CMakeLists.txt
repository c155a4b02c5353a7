# The robot's SQLite store and its export/import document (docs/store.md, docs/export-format.md).
autocolor_library(store
  SOURCES store.cpp records.cpp illuminations.cpp planner_models.cpp lens_calibrations.cpp runs.cpp events.cpp export.cpp import.cpp
          internal/schema.cpp internal/codec.cpp internal/illumination_rows.cpp
          internal/json_field.cpp
  PUBLIC autocolor::color autocolor::illumination nlohmann_json::nlohmann_json
  PRIVATE SQLiteCpp PkgConfig::ZSTD)
