//! Behaviour measured on Mesa OSMesa 22.3.6 with GALLIUM_DRIVER=softpipe.
