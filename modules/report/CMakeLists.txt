flowlens_add_module(report
  SOURCES src/SvgPlot.cpp src/CaseReport.cpp src/PlanesPicture.cpp src/CaseReportRenders.cpp
  PUBLIC_DEPS core analysis io render pipeline review nlohmann_json::nlohmann_json)
