qf_add_test(test_localisation SOURCES test_particle_filter.cpp
            DEPS quadfuzz::localisation qf_alloc_counter LABELS localisation)
