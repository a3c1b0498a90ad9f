flowlens_add_module(review
  SOURCES src/ReviewSession.cpp src/DegreeOfInterest.cpp src/PatientBanner.cpp src/VortexPicking.cpp
          src/CaseScene.cpp src/CaseRender.cpp src/EditHistory.cpp src/CaseRenderOptions.cpp
          src/PlanePlacement.cpp src/SliceQuantity.cpp src/CrossSection.cpp
          src/PlaneTable.cpp src/SessionCutaways.cpp src/PathlineParticles.cpp
  PUBLIC_DEPS core analysis segment cutaway render io pipeline nlohmann_json::nlohmann_json)
