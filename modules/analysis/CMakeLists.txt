flowlens_add_module(analysis
  SOURCES src/VelocityGradient.cpp src/VortexCriteria.cpp src/ResidualVorticity.cpp
          src/ProperOrthogonalDecomposition.cpp src/FlowQuantification.cpp
          src/GaussianSmoothing.cpp src/FlowMetrics.cpp src/VortexRegions.cpp
          src/VortexCoreLines.cpp src/EncodingCheck.cpp src/CriterionNoise.cpp src/SurfaceFlow.cpp
          src/SurfaceColour.cpp src/Statistics.cpp src/MaskedField.cpp src/VesselBox.cpp
          src/FlowFilter.cpp src/VortexDetection.cpp src/Criterion.cpp src/ParticleTraces.cpp
          src/FlowConsistency.cpp src/WallShearStress.cpp src/PulseWaveVelocity.cpp
          src/RelativePressure.cpp src/WorkEnergyPressure.cpp src/LumenPotential.cpp
          src/DivergenceFreeProjection.cpp
  PUBLIC_DEPS core preprocess nlohmann_json::nlohmann_json)
