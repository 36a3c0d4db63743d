facet_module(NAME ecs DEPS facet::core)
