fmu_conformance::suite!(skyhook_controller);
