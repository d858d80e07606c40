# Every third-party package the project uses, found once, here. All come from Debian 12
# (scripts/install-deps.sh installs them).

# LinguistTools (lupdate, lrelease) in every build: the command line is translated too. Network:
# core/live receives Live Link Face's UDP stream.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Concurrent Network Test LinguistTools)
if(AUBS_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets OpenGL OpenGLWidgets Svg PrintSupport)
  # Audio playback and the microphone (qt6-multimedia-dev); the time stretcher is found below with pkg-config.
  find_package(Qt6 6.4 REQUIRED COMPONENTS Multimedia)
  # Debian's Qt 6 build of QCustomPlot (libqcustomplot-dev).
  find_package(QCustomPlotQt6 REQUIRED)
endif()
set(CMAKE_AUTOMOC ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# videoio reads videos through FFmpeg; highgui is never linked because it would pull Qt 5.
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs videoio)

# Debian's VTK config names MPI::MPI_C in the link interface of VTK::mpi: find MPI first.
# VTK's Qt module is built for Qt 5 and is deliberately not requested (widgets/ has its own adapter).
# The headless build (AUBS_BUILD_GUI=OFF, e.g. a cluster node) has no VTK, MPI or X11: no render.
if(AUBS_BUILD_GUI)
  find_package(MPI REQUIRED COMPONENTS C)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonTransforms CommonColor
    FiltersCore FiltersSources
    RenderingCore RenderingOpenGL2 RenderingFreeType InteractionStyle
    IOImage)
endif()

# tinygltf (libtinygltf-dev): a shared library, target TinyGLTF::TinyGLTF (include <tiny_gltf.h>
# without TINYGLTF_IMPLEMENTATION; the library holds it).
find_package(TinyGLTF REQUIRED)

# zlib (zlib1g-dev): the CRC-32 of the checkpoints core/train writes. Found here, at the top, so
# that its imported target is seen wherever aubs_core is linked (the headless build included).
find_package(ZLIB REQUIRED)

# Zip archives (PyTorch checkpoints) are read with minizip (libminizip-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(MINIZIP REQUIRED IMPORTED_TARGET minizip)

# Audio (core/audio): FFmpeg's demuxers, decoders and sample-format conversion (libavformat-dev,
# libavcodec-dev, libswresample-dev, libavutil-dev); OpenCV reads no audio.
pkg_check_modules(FFMPEG_AUDIO REQUIRED IMPORTED_TARGET libavformat libavcodec libswresample libavutil)
# EBU R128 loudness (libebur128-dev).
pkg_check_modules(EBUR128 REQUIRED IMPORTED_TARGET libebur128)
if(AUBS_BUILD_GUI)
  # The playback's time stretcher, tempo changed and pitch kept (libsoundtouch-dev).
  pkg_check_modules(SOUNDTOUCH REQUIRED IMPORTED_TARGET soundtouch)
endif()
