<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FullCarRide" guid="{17396e8b-0004-d537-1502-f6bf6835ee16}" description="7-DOF ride model of a car (body heave, pitch, roll; four wheels on tyres) on a two-track road (flat, bump, sine or ISO 8608), driven by four strut forces; integrated exactly" author="BS-EHSA project" version="0.1.0" generationTool="fmu_framework 0.1.0" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="FullCarRide" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="FullCarRide" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error, with the reason"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning, with the reason"/>
    <Category name="logCalls" description="Every FMI call with its arguments (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" tolerance="0.0000000001" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="m_s" valueReference="0" description="Sprung (body) mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1200" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="I_pitch" valueReference="1" description="Pitch moment of inertia of the body about its centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1800" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="I_roll" valueReference="2" description="Roll moment of inertia of the body about its centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="450" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="a" valueReference="3" description="Centre of gravity to front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="4" description="Centre of gravity to rear axle (wheelbase a + b)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="track_front" valueReference="5" description="Front track width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="track_rear" valueReference="6" description="Rear track width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="m_u_front" valueReference="7" description="Unsprung mass of each front corner" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="40" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="m_u_rear" valueReference="8" description="Unsprung mass of each rear corner" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="40" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_t" valueReference="9" description="Tyre vertical stiffness (all four)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="200000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_t" valueReference="10" description="Tyre damping (all four; 0 for the Zuo-Zhang closed form)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_s_front" valueReference="11" description="Passive spring in each front strut, beside F_strut (0 when the harvester brings its own spring)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="20000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_s_rear" valueReference="12" description="Passive spring in each rear strut, beside F_strut" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="20000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_s_front" valueReference="13" description="Passive damper in each front strut, beside F_strut (0 when the harvester damps)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1500" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_s_rear" valueReference="14" description="Passive damper in each rear strut, beside F_strut" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1500" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="15" description="Vehicle speed (72 km/h by default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="20" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="coherence_decay" valueReference="16" description="ISO 8608 tracks = 1: coherency exp(-coherence_decay n track_front) of the two tracks (0: identical tracks)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bump_height" valueReference="17" description="Height of the 1 - cos bump" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="bump_length" valueReference="18" description="Length of the bump" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bump_position" valueReference="19" description="Distance from the front axle's start to the bump" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="sine_amplitude" valueReference="20" description="Amplitude of the sine road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sine_wavelength" valueReference="21" description="Wavelength of the sine road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="10" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="iso_n_min" valueReference="22" description="Lowest spatial frequency of the ISO 8608 road, cycles/m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="0.011" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="iso_n_max" valueReference="23" description="Highest spatial frequency of the ISO 8608 road, cycles/m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="2.83" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="road" valueReference="24" description="Road: 0 flat, 1 bump, 2 sine, 3 ISO 8608 random (two tracks)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="road_class" valueReference="25" description="ISO 8608 class, 0 = A ... 7 = H (Gd(n0) = 16e-6 * 4^class m^3)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2" min="0" max="7"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="26" description="Seed of the ISO 8608 road's random frequencies and phases" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <ScalarVariable name="tracks" valueReference="27" description="ISO 8608 tracks: 0 independent, 1 coherent (coherence_decay)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="road_sides" valueReference="28" description="Tracks the bump or sine is on: 0 both, 1 left only, 2 right only" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="iso_count" valueReference="29" description="Number of cosines of each ISO 8608 track" causality="parameter" variability="fixed" initial="exact">
      <Integer start="500" min="1" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="F_strut_fl" valueReference="30" description="Strut force on the front left hub, positive up; its reaction acts on the body corner (connect the harvester's F_base)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F_strut_fr" valueReference="31" description="Strut force on the front right hub, positive up; its reaction acts on the body corner (connect the harvester's F_base)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F_strut_rl" valueReference="32" description="Strut force on the rear left hub, positive up; its reaction acts on the body corner (connect the harvester's F_base)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F_strut_rr" valueReference="33" description="Strut force on the rear right hub, positive up; its reaction acts on the body corner (connect the harvester's F_base)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="heave" valueReference="34" description="Body heave at the centre of gravity, up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="heave_rate" valueReference="35" description="Rate of the heave" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1" derivative="35"/>
    </ScalarVariable>
    <ScalarVariable name="heave_acc" valueReference="36" description="Acceleration of the heave" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="36"/>
    </ScalarVariable>
    <ScalarVariable name="pitch" valueReference="37" description="Body pitch, nose up" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate" valueReference="38" description="Rate of the pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="0.01" derivative="38"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_acc" valueReference="39" description="Acceleration of the pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="39"/>
    </ScalarVariable>
    <ScalarVariable name="roll" valueReference="40" description="Body roll, left side up" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="roll_rate" valueReference="41" description="Rate of the roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="0.01" derivative="41"/>
    </ScalarVariable>
    <ScalarVariable name="roll_acc" valueReference="42" description="Acceleration of the roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="42"/>
    </ScalarVariable>
    <ScalarVariable name="y_hub_fl" valueReference="43" description="Hub displacement, front left (connect to the harvester's y_base)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="v_hub_fl" valueReference="44" description="Hub velocity, front left (connect to the harvester's v_base)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1" derivative="44"/>
    </ScalarVariable>
    <ScalarVariable name="a_hub_fl" valueReference="45" description="Hub acceleration, front left (connect to the harvester's a_base)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="45"/>
    </ScalarVariable>
    <ScalarVariable name="x_body_fl" valueReference="46" description="Displacement of the body corner above the front left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_body_fl" valueReference="47" description="Velocity of the body corner, front left (the skyhook controller's body velocity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_body_fl" valueReference="48" description="Acceleration of the body corner, front left" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stroke_fl" valueReference="49" description="Strut stroke, body corner minus hub, front left" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_stroke_fl" valueReference="50" description="Stroke velocity, front left" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="r_road_fl" valueReference="51" description="Road height under the front left tyre" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="F_tyre_fl" valueReference="52" description="Force of the road on the front left tyre, k_t (r - y) + c_t (r' - y'), positive up (static load excluded)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="y_hub_fr" valueReference="53" description="Hub displacement, front right (connect to the harvester's y_base)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="v_hub_fr" valueReference="54" description="Hub velocity, front right (connect to the harvester's v_base)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1" derivative="54"/>
    </ScalarVariable>
    <ScalarVariable name="a_hub_fr" valueReference="55" description="Hub acceleration, front right (connect to the harvester's a_base)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="55"/>
    </ScalarVariable>
    <ScalarVariable name="x_body_fr" valueReference="56" description="Displacement of the body corner above the front right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_body_fr" valueReference="57" description="Velocity of the body corner, front right (the skyhook controller's body velocity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_body_fr" valueReference="58" description="Acceleration of the body corner, front right" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stroke_fr" valueReference="59" description="Strut stroke, body corner minus hub, front right" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_stroke_fr" valueReference="60" description="Stroke velocity, front right" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="r_road_fr" valueReference="61" description="Road height under the front right tyre" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="F_tyre_fr" valueReference="62" description="Force of the road on the front right tyre, k_t (r - y) + c_t (r' - y'), positive up (static load excluded)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="y_hub_rl" valueReference="63" description="Hub displacement, rear left (connect to the harvester's y_base)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="v_hub_rl" valueReference="64" description="Hub velocity, rear left (connect to the harvester's v_base)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1" derivative="64"/>
    </ScalarVariable>
    <ScalarVariable name="a_hub_rl" valueReference="65" description="Hub acceleration, rear left (connect to the harvester's a_base)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="65"/>
    </ScalarVariable>
    <ScalarVariable name="x_body_rl" valueReference="66" description="Displacement of the body corner above the rear left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_body_rl" valueReference="67" description="Velocity of the body corner, rear left (the skyhook controller's body velocity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_body_rl" valueReference="68" description="Acceleration of the body corner, rear left" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stroke_rl" valueReference="69" description="Strut stroke, body corner minus hub, rear left" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_stroke_rl" valueReference="70" description="Stroke velocity, rear left" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="r_road_rl" valueReference="71" description="Road height under the rear left tyre" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="F_tyre_rl" valueReference="72" description="Force of the road on the rear left tyre, k_t (r - y) + c_t (r' - y'), positive up (static load excluded)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="y_hub_rr" valueReference="73" description="Hub displacement, rear right (connect to the harvester's y_base)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="v_hub_rr" valueReference="74" description="Hub velocity, rear right (connect to the harvester's v_base)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1" derivative="74"/>
    </ScalarVariable>
    <ScalarVariable name="a_hub_rr" valueReference="75" description="Hub acceleration, rear right (connect to the harvester's a_base)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="75"/>
    </ScalarVariable>
    <ScalarVariable name="x_body_rr" valueReference="76" description="Displacement of the body corner above the rear right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_body_rr" valueReference="77" description="Velocity of the body corner, rear right (the skyhook controller's body velocity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_body_rr" valueReference="78" description="Acceleration of the body corner, rear right" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stroke_rr" valueReference="79" description="Strut stroke, body corner minus hub, rear right" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_stroke_rr" valueReference="80" description="Stroke velocity, rear right" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="r_road_rr" valueReference="81" description="Road height under the rear right tyre" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="F_tyre_rr" valueReference="82" description="Force of the road on the rear right tyre, k_t (r - y) + c_t (r' - y'), positive up (static load excluded)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="x_road" valueReference="83" description="Distance travelled by the front axle" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="heave_0" valueReference="84" description="Body heave at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_0" valueReference="85" description="Body pitch at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roll_0" valueReference="86" description="Body roll at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y_hub_fl_0" valueReference="87" description="Hub displacement, front left, at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y_hub_fr_0" valueReference="88" description="Hub displacement, front right, at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y_hub_rl_0" valueReference="89" description="Hub displacement, rear left, at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y_hub_rr_0" valueReference="90" description="Hub displacement, rear right, at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="heave_rate_0" valueReference="91" description="Rate of the heave at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate_0" valueReference="92" description="Rate of the pitch at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roll_rate_0" valueReference="93" description="Rate of the roll at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_hub_fl_0" valueReference="94" description="Hub velocity, front left, at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_hub_fr_0" valueReference="95" description="Hub velocity, front right, at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_hub_rl_0" valueReference="96" description="Hub velocity, rear left, at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_hub_rr_0" valueReference="97" description="Hub velocity, rear right, at the start time, from static equilibrium (0: the car starts at rest in equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
      <Unknown index="47" dependencies="35 38 41"/>
      <Unknown index="48" dependencies="36 39 42"/>
      <Unknown index="49" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
      <Unknown index="50" dependencies="35 38 41 44"/>
      <Unknown index="51" dependencies="36 39 42 45"/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies="44 45"/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
      <Unknown index="57" dependencies="35 38 41"/>
      <Unknown index="58" dependencies="36 39 42"/>
      <Unknown index="59" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
      <Unknown index="60" dependencies="35 38 41 54"/>
      <Unknown index="61" dependencies="36 39 42 55"/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies="54 55"/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
      <Unknown index="67" dependencies="35 38 41"/>
      <Unknown index="68" dependencies="36 39 42"/>
      <Unknown index="69" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
      <Unknown index="70" dependencies="35 38 41 64"/>
      <Unknown index="71" dependencies="36 39 42 65"/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies="64 65"/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
      <Unknown index="77" dependencies="35 38 41"/>
      <Unknown index="78" dependencies="36 39 42"/>
      <Unknown index="79" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
      <Unknown index="80" dependencies="35 38 41 74"/>
      <Unknown index="81" dependencies="36 39 42 75"/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies="74 75"/>
      <Unknown index="84" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="36" dependencies="36"/>
      <Unknown index="37" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
      <Unknown index="39" dependencies="39"/>
      <Unknown index="40" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
      <Unknown index="42" dependencies="42"/>
      <Unknown index="43" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
      <Unknown index="45" dependencies="45"/>
      <Unknown index="46" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
      <Unknown index="55" dependencies="55"/>
      <Unknown index="56" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
      <Unknown index="65" dependencies="65"/>
      <Unknown index="66" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
      <Unknown index="75" dependencies="75"/>
      <Unknown index="76" dependencies="31 32 33 34 35 36 38 39 41 42 44 45 54 55 64 65 74 75"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
