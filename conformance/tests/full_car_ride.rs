fmu_conformance::suite!(full_car_ride);
