<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RollingBearing" instantiationToken="{8c4e0f4a-3b9e-4c61-9d52-6a1f2b7e0c01}" description="Non-linear 6-DOF rolling-element bearing rig: shaft and inner race, housing and outer race, 15 kHz resonator; Hertzian ball contacts, slip, localized spalls. Load and speed in, vibration out." version="0.1.0" license="MIT" generationTool="bearing-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="RollingBearing" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
      <DisplayUnit name="um" factor="1000000"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="g" factor="0.10197162129779283"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m^n"/>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="GPa" factor="0.000000001"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m">
      <BaseUnit kg="1" m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/kg">
      <BaseUnit kg="-1"/>
    </Unit>
    <Unit name="N2/Hz">
      <BaseUnit kg="2" m="2" s="-3"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="OuterRaceway">
      <Item name="spherical" value="1" description="self-aligning spherical outer raceway"/>
      <Item name="groove" value="2" description="deep-groove outer raceway"/>
    </EnumerationType>
    <EnumerationType name="FaultLocation">
      <Item name="none" value="0" description="healthy bearing"/>
      <Item name="outer_race" value="1" description="spall on the outer race"/>
      <Item name="inner_race" value="2" description="spall on the inner race"/>
      <Item name="ball" value="3" description="spall on one ball"/>
    </EnumerationType>
    <EnumerationType name="SpallProfile">
      <Item name="rectangular" value="1" description="full effective depth across the spall, sharp edges (the chapter)"/>
      <Item name="ball_path" value="2" description="depth follows the ball over the edges"/>
    </EnumerationType>
    <EnumerationType name="BearingType">
      <Item name="deep_groove_ball" value="1" description="ball bearing, point contact (Hertz, n = 3/2; outer raceway from bearing.outer_raceway)"/>
      <Item name="cylindrical_roller" value="2" description="cylindrical roller bearing, line contact (Palmgren, n = 10/9; contact angle 0)"/>
    </EnumerationType>
    <EnumerationType name="SolverMethod">
      <Item name="dopri5" value="1" description="Dormand-Prince 5(4) under the step cap solver.max_step"/>
      <Item name="exponential" value="2" description="exponential Runge-Kutta (ETDRK4): springs and dampers exact, no step cap (docs/model.md section 7)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="informational messages: initialization results, resets"/>
    <Category name="logStatusWarning" description="messages of calls that return fmi2Warning"/>
    <Category name="logStatusError" description="messages of calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="messages of calls that return fmi2Fatal"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" tolerance="0.0000005" stepSize="0.00001953125"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous" unit="s"/>
    <UInt64 name="bearing.n_balls" valueReference="1" description="number of balls N_b" causality="structuralParameter" variability="fixed" initial="exact" min="3" start="12"/>
    <Float64 name="bearing.pitch_diameter" valueReference="2" description="pitch diameter D_p" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" start="0.03444"/>
    <Float64 name="bearing.ball_diameter" valueReference="3" description="ball diameter D_b" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" start="0.00712"/>
    <Float64 name="bearing.contact_angle" valueReference="4" description="contact angle alpha" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" max="1.5707963267948966" start="0.0"/>
    <Float64 name="bearing.radial_clearance" valueReference="5" description="radial clearance per ball g (half the diametral clearance)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" start="0.0"/>
    <Float64 name="bearing.inner_groove_curvature" valueReference="6" description="inner groove curvature ratio f_i = r_groove/D_b" causality="parameter" variability="fixed" initial="exact" min="0.5" max="1.0" start="0.52"/>
    <Enumeration name="bearing.outer_raceway" valueReference="7" description="outer raceway shape" causality="parameter" variability="fixed" initial="exact" declaredType="OuterRaceway" start="1"/>
    <Float64 name="bearing.outer_groove_curvature" valueReference="8" description="outer groove curvature ratio f_o (groove raceway only)" causality="parameter" variability="fixed" initial="exact" min="0.5" max="1.0" start="0.53"/>
    <Float64 name="material.youngs_modulus" valueReference="9" description="Young's modulus of balls and races" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0.0" start="208000000000.0"/>
    <Float64 name="material.poisson_ratio" valueReference="10" description="Poisson's ratio of balls and races" causality="parameter" variability="fixed" initial="exact" min="0.0" max="0.5" start="0.3"/>
    <Float64 name="contact.stiffness" valueReference="11" description="load-deflection constant K of Q = K delta^n; 0 = from geometry and material" causality="parameter" variability="fixed" initial="exact" unit="N/m^n" min="0.0" start="0.0"/>
    <Float64 name="contact.exponent" valueReference="12" description="load-deflection exponent n of a given contact.stiffness (from geometry: 1.5 balls, 10/9 rollers)" causality="parameter" variability="fixed" initial="exact" min="1.0" start="1.5"/>
    <Float64 name="outer.mass" valueReference="13" description="mass of outer race and housing m_o" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.0" start="1.043"/>
    <Float64 name="outer.stiffness" valueReference="14" description="housing support stiffness k_o" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" start="313000000.0"/>
    <Float64 name="outer.damping" valueReference="15" description="housing support damping c_o" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" start="2210.7"/>
    <Float64 name="resonator.mass" valueReference="16" description="unit resonator mass m_r" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.0" start="1.0"/>
    <Float64 name="resonator.stiffness" valueReference="17" description="resonator stiffness k_r" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" start="4535000000.0"/>
    <Float64 name="resonator.damping" valueReference="18" description="resonator damping c_r" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" start="4812.0"/>
    <Enumeration name="fault.location" valueReference="19" description="where the spall is" causality="parameter" variability="fixed" initial="exact" declaredType="FaultLocation" start="0"/>
    <Float64 name="fault.width" valueReference="20" description="circumferential spall width W" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" start="0.001"/>
    <Float64 name="fault.depth" valueReference="21" description="spall depth D" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" start="0.00075"/>
    <Float64 name="fault.angle" valueReference="22" description="angle of the outer spall centre / of the inner spall centre at t = 0" causality="parameter" variability="fixed" initial="exact" unit="rad" start="1.5707963267948966"/>
    <Int32 name="fault.ball" valueReference="23" description="the ball that carries a ball spall (1-based)" causality="parameter" variability="fixed" initial="exact" min="1" start="1"/>
    <Enumeration name="fault.profile" valueReference="24" description="depth profile across the spall" causality="parameter" variability="fixed" initial="exact" declaredType="SpallProfile" start="1"/>
    <Float64 name="slip.amplitude" valueReference="25" description="slip jitter amplitude phi_slip (redrawn on the unloaded side)" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.01"/>
    <Int32 name="slip.seed" valueReference="26" description="seed of the slip generator (ChaCha8)" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="sensor.noise_rms" valueReference="27" description="RMS of Gaussian noise added to sensor.ax and sensor.ay at each communication point" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0.0" start="0.0"/>
    <Int32 name="sensor.noise_seed" valueReference="28" description="seed of the sensor-noise generator" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="sensor.antialias_hz" valueReference="140" description="-3 dB corner of the acquisition's Butterworth anti-alias low-pass on sensor.ax, sensor.ay as sampled at the communication points, below half the sample rate 1/h (0: no filter)" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.0" start="0.0"/>
    <Int32 name="sensor.antialias_order" valueReference="141" description="Butterworth order of the anti-alias low-pass (1-8; each pair of orders is a second-order section)" causality="parameter" variability="fixed" initial="exact" min="1" max="8" start="4"/>
    <Float64 name="solver.rel_tol" valueReference="29" description="integrator relative tolerance (a tighter fmi2SetupExperiment tolerance is used instead)" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="5e-7"/>
    <Float64 name="solver.max_step" valueReference="30" description="largest integrator step" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-9" start="1.953125e-5"/>
    <Enumeration name="solver.method" valueReference="120" description="integration scheme (the exponential one ignores solver.max_step)" causality="parameter" variability="fixed" initial="exact" declaredType="SolverMethod" start="1"/>
    <Int32 name="solver.keep_angles" valueReference="125" description="1: a new input at an unchanged shaft speed keeps the angles and the events scheduled from them (no re-referencing: faster for a host that sets inputs at every step, last bits differ); 0: re-reference at every new input" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Float64 name="inner.mass" valueReference="31" description="mass of shaft and inner race m_i" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.0" start="1.507"/>
    <Float64 name="inner.stiffness" valueReference="32" description="shaft centring stiffness k_i" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" start="147000.0"/>
    <Float64 name="inner.damping" valueReference="33" description="shaft damping c_i" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" start="1376.8"/>
    <Float64 name="unbalance.mass_eccentricity" valueReference="34" description="rotating unbalance m_u e on the shaft" causality="parameter" variability="fixed" initial="exact" unit="kg.m" min="0.0" start="0.0"/>
    <Float64 name="rig.resonator.gain" valueReference="36" description="factor on the resonator's acceleration in the sensor signal (1: the bare model)" causality="parameter" variability="fixed" initial="exact" min="0.0" start="1.0"/>
    <Float64 name="rig.mode1.frequency" valueReference="37" description="natural frequency of the transfer path's mode 1" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.0" start="1500.0"/>
    <Float64 name="rig.mode1.damping" valueReference="38" description="damping ratio of mode 1 (fraction of critical)" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.03"/>
    <Float64 name="rig.mode1.gain" valueReference="39" description="accelerance of mode 1 above resonance, m/s2 per N on the housing (0: off)" causality="parameter" variability="fixed" initial="exact" unit="1/kg" min="0.0" start="0.0"/>
    <Float64 name="rig.mode2.frequency" valueReference="40" description="natural frequency of the transfer path's mode 2" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.0" start="3500.0"/>
    <Float64 name="rig.mode2.damping" valueReference="41" description="damping ratio of mode 2 (fraction of critical)" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.03"/>
    <Float64 name="rig.mode2.gain" valueReference="42" description="accelerance of mode 2 above resonance, m/s2 per N on the housing (0: off)" causality="parameter" variability="fixed" initial="exact" unit="1/kg" min="0.0" start="0.0"/>
    <Float64 name="rig.mode3.frequency" valueReference="43" description="natural frequency of the transfer path's mode 3" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.0" start="6000.0"/>
    <Float64 name="rig.mode3.damping" valueReference="44" description="damping ratio of mode 3 (fraction of critical)" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.03"/>
    <Float64 name="rig.mode3.gain" valueReference="45" description="accelerance of mode 3 above resonance, m/s2 per N on the housing (0: off)" causality="parameter" variability="fixed" initial="exact" unit="1/kg" min="0.0" start="0.0"/>
    <Float64 name="rig.mode4.frequency" valueReference="46" description="natural frequency of the transfer path's mode 4" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.0" start="11000.0"/>
    <Float64 name="rig.mode4.damping" valueReference="47" description="damping ratio of mode 4 (fraction of critical)" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.03"/>
    <Float64 name="rig.mode4.gain" valueReference="48" description="accelerance of mode 4 above resonance, m/s2 per N on the housing (0: off)" causality="parameter" variability="fixed" initial="exact" unit="1/kg" min="0.0" start="0.0"/>
    <Float64 name="rig.shaft.unbalance" valueReference="49" description="rotor unbalance m_u e: a force m_u e omega_s^2 at 1x on the transfer path" causality="parameter" variability="fixed" initial="exact" unit="kg.m" min="0.0" start="0.0"/>
    <Float64 name="rig.shaft.misalignment" valueReference="51" description="amplitude of the 2x misalignment force on the transfer path" causality="parameter" variability="fixed" initial="exact" unit="N" min="0.0" start="0.0"/>
    <Float64 name="rig.shaft.looseness" valueReference="52" description="amplitude of the 1x term of the looseness series (k x along the load, each decay times the last)" causality="parameter" variability="fixed" initial="exact" unit="N" min="0.0" start="0.0"/>
    <Float64 name="rig.shaft.looseness_decay" valueReference="53" description="ratio of successive looseness harmonics" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.5"/>
    <Float64 name="rig.background.force_psd" valueReference="54" description="one-sided PSD of white force noise on the transfer path (coloured by the modes)" causality="parameter" variability="fixed" initial="exact" unit="N2/Hz" min="0.0" start="0.0"/>
    <Float64 name="rig.background.lowfreq_rms" valueReference="55" description="RMS of the first-order low-pass background acceleration" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0.0" start="0.0"/>
    <Float64 name="rig.background.lowfreq_corner" valueReference="56" description="corner frequency of the low-pass background" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.0" start="20.0"/>
    <Float64 name="rig.speed.fluctuation_rms" valueReference="57" description="RMS of the relative shaft-speed fluctuation (applied at each communication point)" causality="parameter" variability="fixed" initial="exact" min="0.0" max="0.1" start="0.0"/>
    <Float64 name="rig.speed.fluctuation_frequency" valueReference="58" description="highest frequency of the shaft-speed fluctuation" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.0" start="1.0"/>
    <Float64 name="rig.ball.wander" valueReference="59" description="RMS change of the ball's spin-axis angle per spall pass (0: fixed axis, every pass strikes)" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.0"/>
    <Float64 name="rig.ball.strike_halfangle" valueReference="60" description="how far off the contact track a ball spall still strikes" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" max="1.5707963267948966" start="0.3"/>
    <Int32 name="rig.seed" valueReference="61" description="seed of the rig's random draws (background, phases, spin-axis walk)" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="rig.drive.line_frequency" valueReference="62" description="the supply's electrical frequency f_e: the drive's tones beat at 2 f_e" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.0" start="60.0"/>
    <Float64 name="rig.drive.modulation" valueReference="63" description="depth of the drive tones' amplitude modulation at 2 f_e" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.5"/>
    <Float64 name="rig.drive.carrier_frequency" valueReference="64" description="fundamental of the drive's tone series (inverter carrier, slot tones)" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.0" start="4000.0"/>
    <Float64 name="rig.drive.carrier_level" valueReference="65" description="RMS of the drive tones' fundamental at the sensor (0: no drive tones)" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0.0" start="0.0"/>
    <Float64 name="rig.drive.carrier_decay" valueReference="66" description="ratio of successive harmonics of the drive's tone series" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.5"/>
    <Float64 name="rig.mount.frequency" valueReference="130" description="natural frequency of the machine on its mounts (the housing's rigid-body mode)" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.0" start="10.0"/>
    <Float64 name="rig.mount.damping" valueReference="131" description="damping ratio of the mount mode (fraction of critical)" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.1"/>
    <Float64 name="rig.mount.gain" valueReference="132" description="1/mass of the machine on its mounts: m/s2 per N on the housing above the mount frequency (0: off)" causality="parameter" variability="fixed" initial="exact" unit="1/kg" min="0.0" start="0.0"/>
    <Enumeration name="fault2.location" valueReference="72" description="where spall 2 is (as fault.location)" causality="parameter" variability="fixed" initial="exact" declaredType="FaultLocation" start="0"/>
    <Float64 name="fault2.width" valueReference="73" description="circumferential width of spall 2" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" start="0.001"/>
    <Float64 name="fault2.depth" valueReference="74" description="depth of spall 2" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" start="0.00075"/>
    <Float64 name="fault2.angle" valueReference="75" description="angle of the centre of spall 2 (as fault.angle)" causality="parameter" variability="fixed" initial="exact" unit="rad" start="1.5707963267948966"/>
    <Int32 name="fault2.ball" valueReference="76" description="the ball that carries spall 2 if it is on a ball (1-based)" causality="parameter" variability="fixed" initial="exact" min="1" start="1"/>
    <Enumeration name="fault2.profile" valueReference="77" description="depth profile across spall 2" causality="parameter" variability="fixed" initial="exact" declaredType="SpallProfile" start="1"/>
    <Enumeration name="fault3.location" valueReference="78" description="where spall 3 is (as fault.location)" causality="parameter" variability="fixed" initial="exact" declaredType="FaultLocation" start="0"/>
    <Float64 name="fault3.width" valueReference="79" description="circumferential width of spall 3" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" start="0.001"/>
    <Float64 name="fault3.depth" valueReference="80" description="depth of spall 3" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" start="0.00075"/>
    <Float64 name="fault3.angle" valueReference="81" description="angle of the centre of spall 3 (as fault.angle)" causality="parameter" variability="fixed" initial="exact" unit="rad" start="1.5707963267948966"/>
    <Int32 name="fault3.ball" valueReference="82" description="the ball that carries spall 3 if it is on a ball (1-based)" causality="parameter" variability="fixed" initial="exact" min="1" start="1"/>
    <Enumeration name="fault3.profile" valueReference="83" description="depth profile across spall 3" causality="parameter" variability="fixed" initial="exact" declaredType="SpallProfile" start="1"/>
    <Enumeration name="fault4.location" valueReference="84" description="where spall 4 is (as fault.location)" causality="parameter" variability="fixed" initial="exact" declaredType="FaultLocation" start="0"/>
    <Float64 name="fault4.width" valueReference="85" description="circumferential width of spall 4" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" start="0.001"/>
    <Float64 name="fault4.depth" valueReference="86" description="depth of spall 4" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" start="0.00075"/>
    <Float64 name="fault4.angle" valueReference="87" description="angle of the centre of spall 4 (as fault.angle)" causality="parameter" variability="fixed" initial="exact" unit="rad" start="1.5707963267948966"/>
    <Int32 name="fault4.ball" valueReference="88" description="the ball that carries spall 4 if it is on a ball (1-based)" causality="parameter" variability="fixed" initial="exact" min="1" start="1"/>
    <Enumeration name="fault4.profile" valueReference="89" description="depth profile across spall 4" causality="parameter" variability="fixed" initial="exact" declaredType="SpallProfile" start="1"/>
    <Int32 name="waviness.outer.order" valueReference="90" description="number of waves p around the outer race (fixed in the housing)" causality="parameter" variability="fixed" initial="exact" min="0" max="500" start="0"/>
    <Float64 name="waviness.outer.amplitude" valueReference="91" description="radius amplitude of the waviness of the outer race (fixed in the housing) (0: round)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1e-5" start="0.0"/>
    <Float64 name="waviness.outer.phase" valueReference="92" description="phase psi of the waviness of the outer race (fixed in the housing): radius excess A cos(p theta + psi)" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.0"/>
    <Int32 name="waviness.inner.order" valueReference="93" description="number of waves p around the inner race (on the shaft)" causality="parameter" variability="fixed" initial="exact" min="0" max="500" start="0"/>
    <Float64 name="waviness.inner.amplitude" valueReference="94" description="radius amplitude of the waviness of the inner race (on the shaft) (0: round)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1e-5" start="0.0"/>
    <Float64 name="waviness.inner.phase" valueReference="95" description="phase psi of the waviness of the inner race (on the shaft): radius excess A cos(p theta + psi)" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.0"/>
    <Int32 name="waviness.ball.order" valueReference="96" description="number of waves p around each ball (0 with a phase step: a spread of ball diameters)" causality="parameter" variability="fixed" initial="exact" min="0" max="500" start="0"/>
    <Float64 name="waviness.ball.amplitude" valueReference="97" description="radius amplitude of the balls' waviness (0: round balls)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1e-5" start="0.0"/>
    <Float64 name="waviness.ball.phase" valueReference="98" description="phase of ball 1's waviness" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.0"/>
    <Float64 name="waviness.ball.phase_step" valueReference="99" description="phase increment of the waviness from one ball to the next (0: all balls in phase)" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.0"/>
    <Enumeration name="bearing.type" valueReference="107" description="what rolls between the races: balls (point contact) or cylindrical rollers (line contact)" causality="parameter" variability="fixed" initial="exact" declaredType="BearingType" start="1"/>
    <Float64 name="bearing.roller_length" valueReference="108" description="effective roller length l of the line contact (cylindrical rollers only)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" start="0.00712"/>
    <UInt64 name="bearing.rows" valueReference="110" description="rows of bearing.n_balls balls between the same two races (2: a double-row bearing)" causality="structuralParameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Float64 name="bearing.row_stagger" valueReference="111" description="offset of the second row's balls in the cage from the first row's, as a fraction of the ball pitch 2 pi/bearing.n_balls (0: side by side)" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.0"/>
    <Int32 name="fault.row" valueReference="112" description="the row the spall is on (1-based): the row whose raceway carries it, or the row of its ball" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Int32 name="fault2.row" valueReference="113" description="the row spall 2 is on (1-based): the row whose raceway carries it, or the row of its ball" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Int32 name="fault3.row" valueReference="114" description="the row spall 3 is on (1-based): the row whose raceway carries it, or the row of its ball" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Int32 name="fault4.row" valueReference="115" description="the row spall 4 is on (1-based): the row whose raceway carries it, or the row of its ball" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Float64 name="contact.stiffness_used" valueReference="50" description="the load-deflection constant K actually used" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N/m^n"/>
    <Float64 name="shaft.speed" valueReference="100" description="shaft angular speed omega_s" causality="input" variability="continuous" unit="rad/s" start="157.07963267948966"/>
    <Float64 name="load.x" valueReference="101" description="external load on the inner race, x" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="load.y" valueReference="102" description="external load on the inner race, y" causality="input" variability="continuous" unit="N" start="50.0"/>
    <Float64 name="inner.x" valueReference="200" description="inner race displacement x" causality="output" variability="continuous" unit="m"/>
    <Float64 name="inner.y" valueReference="201" description="inner race displacement y" causality="output" variability="continuous" unit="m"/>
    <Float64 name="outer.x" valueReference="202" description="outer race (housing) displacement x" causality="output" variability="continuous" unit="m"/>
    <Float64 name="outer.y" valueReference="203" description="outer race (housing) displacement y" causality="output" variability="continuous" unit="m"/>
    <Float64 name="resonator.x" valueReference="204" description="resonator displacement x" causality="output" variability="continuous" unit="m"/>
    <Float64 name="resonator.y" valueReference="205" description="resonator displacement y" causality="output" variability="continuous" unit="m"/>
    <Float64 name="sensor.ax" valueReference="206" description="resonator acceleration x (sensor)" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="sensor.ay" valueReference="207" description="resonator acceleration y (sensor, the chapter's accelerometer)" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="contact.fx" valueReference="208" description="total force of the balls on the outer race, x" causality="output" variability="continuous" unit="N"/>
    <Float64 name="contact.fy" valueReference="209" description="total force of the balls on the outer race, y" causality="output" variability="continuous" unit="N"/>
    <Float64 name="contact.max_ball_load" valueReference="210" description="largest ball load" causality="output" variability="continuous" unit="N"/>
    <Int32 name="contact.loaded_balls" valueReference="211" description="number of balls in contact" causality="output" variability="discrete"/>
    <Float64 name="cage.angle" valueReference="212" description="cage angle, wrapped to [0, 2 pi)" causality="output" variability="continuous" unit="rad"/>
    <Float64 name="freq.ftf" valueReference="213" description="fundamental train frequency at the current speed" causality="output" variability="continuous" unit="Hz"/>
    <Float64 name="freq.bpfo" valueReference="214" description="ball pass frequency, outer race, at the current speed" causality="output" variability="continuous" unit="Hz"/>
    <Float64 name="freq.bpfi" valueReference="215" description="ball pass frequency, inner race, at the current speed" causality="output" variability="continuous" unit="Hz"/>
    <Float64 name="freq.bsf" valueReference="216" description="ball spin frequency at the current speed" causality="output" variability="continuous" unit="Hz"/>
    <Float64 name="ball.load" valueReference="219" description="contact load Q_j of each ball" causality="output" variability="continuous" unit="N">
      <Dimension valueReference="1"/>
      <Dimension valueReference="110"/>
    </Float64>
    <Float64 name="ball.deflection" valueReference="220" description="contact deflection delta_j of each ball (negative: the gap of an unloaded ball)" causality="output" variability="continuous" unit="m">
      <Dimension valueReference="1"/>
      <Dimension valueReference="110"/>
    </Float64>
    <Float64 name="ball.angle" valueReference="221" description="angular position of each ball (cage angle plus its place in the cage), wrapped to [0, 2 pi)" causality="output" variability="continuous" unit="rad">
      <Dimension valueReference="1"/>
      <Dimension valueReference="110"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="200" dependencies="" dependenciesKind=""/>
    <Output valueReference="201" dependencies="" dependenciesKind=""/>
    <Output valueReference="202" dependencies="" dependenciesKind=""/>
    <Output valueReference="203" dependencies="" dependenciesKind=""/>
    <Output valueReference="204" dependencies="" dependenciesKind=""/>
    <Output valueReference="205" dependencies="" dependenciesKind=""/>
    <Output valueReference="206" dependencies="" dependenciesKind=""/>
    <Output valueReference="207" dependencies="" dependenciesKind=""/>
    <Output valueReference="208" dependencies="" dependenciesKind=""/>
    <Output valueReference="209" dependencies="" dependenciesKind=""/>
    <Output valueReference="210" dependencies="" dependenciesKind=""/>
    <Output valueReference="211" dependencies="" dependenciesKind=""/>
    <Output valueReference="212" dependencies="" dependenciesKind=""/>
    <Output valueReference="213" dependencies="100" dependenciesKind="dependent"/>
    <Output valueReference="214" dependencies="100" dependenciesKind="dependent"/>
    <Output valueReference="215" dependencies="100" dependenciesKind="dependent"/>
    <Output valueReference="216" dependencies="100" dependenciesKind="dependent"/>
    <Output valueReference="219" dependencies="" dependenciesKind=""/>
    <Output valueReference="220" dependencies="" dependenciesKind=""/>
    <Output valueReference="221" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="208"/>
    <InitialUnknown valueReference="209"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="215"/>
    <InitialUnknown valueReference="216"/>
    <InitialUnknown valueReference="219"/>
    <InitialUnknown valueReference="220"/>
    <InitialUnknown valueReference="221"/>
  </ModelStructure>
</fmiModelDescription>
