<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="SkyhookController" instantiationToken="{61651bab-d15c-53d9-7a63-610a27e67904}" description="Semi-active skyhook control of a BS-EHSA: the load resistance that realises the skyhook damping where it is dissipative" author="BS-EHSA project" version="0.1.0" generationTool="fmu_framework 0.1.0" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="SkyhookController" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="N.s.Ohm/m">
      <BaseUnit kg="2" m="2" s="-4" A="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error, with the reason"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning, with the reason"/>
    <Category name="logCalls" description="Every FMI call with its arguments (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" tolerance="0.0000000001" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="c_sky" valueReference="0" description="Skyhook damping coefficient: the body force sought is -c_sky v_body" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="1500" min="0"/>
    <Float64 name="K" valueReference="1" description="The harvester's c_eq (R_int + R_load), constant in R_load: k_e k_t k_g^2 eta_g^2 / (d eta_b)^2 (Eq. 8; 34836 for Table 1)" causality="parameter" variability="fixed" initial="exact" unit="N.s.Ohm/m" start="34835.86" min="0"/>
    <Float64 name="R_int" valueReference="2" description="The harvester's internal resistance" causality="parameter" variability="fixed" initial="exact" unit="Ohm" start="10.2" min="0"/>
    <Float64 name="R_min" valueReference="3" description="Smallest load resistance (most damping)" causality="parameter" variability="fixed" initial="exact" unit="Ohm" start="10" min="0"/>
    <Float64 name="R_max" valueReference="4" description="Largest load resistance (least damping); used where the skyhook force is not dissipative" causality="parameter" variability="fixed" initial="exact" unit="Ohm" start="490" min="0"/>
    <Float64 name="v_body" valueReference="5" description="Absolute velocity of the body corner above the strut (FullCarRide.v_body_*)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="v_stroke" valueReference="6" description="Stroke velocity, body minus hub (the harvester's v, or FullCarRide.v_stroke_*)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="R_load" valueReference="7" description="Load resistance for the harvester (connect to BallScrewEHSA.R_load), held over the next step" causality="output" variability="discrete" initial="calculated" unit="Ohm"/>
    <Float64 name="c_des" valueReference="8" description="Damping the skyhook law asks for, c_sky v_body / v_stroke where dissipative, else 0" causality="output" variability="discrete" initial="calculated" unit="N.s/m"/>
    <Float64 name="c_strut" valueReference="9" description="Damping the harvester gives at R_load, K / (R_int + R_load)" causality="output" variability="discrete" initial="calculated" unit="N.s/m"/>
    <Float64 name="time" valueReference="10" description="Simulation time" causality="independent" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7" dependencies="5 6"/>
    <Output valueReference="8" dependencies="5 6"/>
    <Output valueReference="9" dependencies="5 6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
  </ModelStructure>
</fmiModelDescription>
