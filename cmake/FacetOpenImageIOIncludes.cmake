# Debian 12's OpenImageIO config lists /usr/include/opencv4 (from an optional plugin) among its include
# directories; CMake rejects the target when that directory is absent, so keep only directories that exist.
foreach(oiio_target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  get_target_property(oiio_dirs ${oiio_target} INTERFACE_INCLUDE_DIRECTORIES)
  if(oiio_dirs)
    set(oiio_existing "")
    foreach(dir IN LISTS oiio_dirs)
      if(EXISTS "${dir}")
        list(APPEND oiio_existing "${dir}")
      endif()
    endforeach()
    set_target_properties(${oiio_target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${oiio_existing}")
  endif()
endforeach()
