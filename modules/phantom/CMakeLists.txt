flowlens_add_module(phantom
  SOURCES src/Waveform.cpp src/AorticArchPhantom.cpp src/AneurysmPhantom.cpp src/TorusPhantom.cpp src/StraightTubePhantoms.cpp
          src/PhantomFactory.cpp src/MrForwardModel.cpp src/EddyCurrentField.cpp src/GroundTruth.cpp src/VortexTruth.cpp
  PUBLIC_DEPS core)
