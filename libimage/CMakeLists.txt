repose_add_library(image)
# libOSMesa is opened at run time (src/osmesa_gl.cpp), so only its headers are needed here: a
# machine without it runs everything but rendering, which then reports a clear error.
target_include_directories(repose_image PRIVATE ${OSMESA_INCLUDE_DIRS})
# PNG and JPEG are decoded with libpng and libjpeg directly (src/png_decoder.cpp, jpeg_decoder.cpp):
# their messages become a photo's warnings and errors instead of lines on stderr.
find_package(PNG QUIET)
repose_require(PNG_FOUND libpng-dev "libpng")
find_package(JPEG QUIET)
repose_require(JPEG_FOUND libjpeg62-turbo-dev "libjpeg (libjpeg-turbo)")
target_link_libraries(repose_image PUBLIC opencv_core opencv_imgproc opencv_imgcodecs
                      PRIVATE PNG::PNG JPEG::JPEG ${CMAKE_DL_LIBS})
