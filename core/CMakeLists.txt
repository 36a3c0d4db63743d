facet_module(NAME core DEPS glm::glm Threads::Threads)
