// The scene schema's keys, one section each (cli/scene/schema.cpp assembles them in order).
#include "cli/scene/schema_keys.hpp"

namespace grit::scene::schema_keys {

// The top-level keys of a scene.
void top_level_keys(std::vector<KeySpec>& s) {
  auto add = [&](KeySpec spec) { s.push_back(std::move(spec)); };
  // ---- top level ----
  add(Key("title", T::string).def("\"\"").doc("One line naming the case, for the summary and the output files."));
  add(Key("description", T::string).def("\"\"").doc("Free text: what the case is and where its inputs come from."));
  add(Key("materials", T::string)
          .def("\"materials.toml\"")
          .doc("The materials file, relative to the scene file's folder."));
  add(Key("effects", T::strings)
          .required()
          .one_of(names_of_effects())
          .doc("The physics to simulate, as an explicit list: nothing else runs (see Effects)."));
  add(Key("gravity", T::reals)
          .unit("m/s^2")
          .length(-1)
          .computed("[0, -9.81] (2D), [0, -9.81, 0] (3D)")
          .with({"gravity"})
          .doc("Gravitational acceleration on the target and the impactors; accepted only when `effects` lists "
               "gravity."));
  add(Key("target", T::table)
          .required()
          .doc("The SPH target: material, resolution, and either a box (with clamped faces) or bodies."));
  add(Key("impactor", T::tables)
          .optional("none: the target alone (then `end.time`)")
          .doc("One `[[impactor]]` table per rigid body."));
  add(Key("contact", T::table).def("").doc("Penalty contact between the impactor surfaces and the target particles."));
  add(Key("numerics", T::table).def("").doc("Numerical parameters of the SPH target."));
  add(Key("rigid", T::table).def("").doc("The rigid-body solver."));
  add(Key("output", T::table).def("").doc("What is written, and how often."));
  add(Key("end", T::table).required().doc("When the run stops: `time`, or `after_contact` with `max_time`."));
  add(Key("stability", T::table).def("").doc("Limits of the divergence detector: a run that leaves them stops with a diagnosis."));
  add(Key("sequence", T::table)
          .optional("none: one impact")
          .doc("Sequential impacts of the `[[impactor]]` on one target, the deformed and damaged target carried from "
               "one impact to the next (docs/campaigns.md, Sequential impacts)."));
}

// [target] and the material tables (target.material, materials.toml).
void target_keys(std::vector<KeySpec>& s) {
  auto add = [&](KeySpec spec) { s.push_back(std::move(spec)); };
  // ---- [target] ----
  add(Key("target.material", T::material)
          .required()
          .doc("A material name of the materials file, or a `[target.material]` table (see Material tables)."));
  add(Key("target.dimension", T::integer)
          .required()
          .ge(2)
          .le(3)
          .doc("2: plane strain in the x-y plane, per metre of thickness in z; 3: full 3D."));
  add(Key("target.lower", T::reals)
          .unit("m")
          .length(-1)
          .optional("required without [[target.body]]")
          .doc("Lower corner of the target box (the box form)."));
  add(Key("target.upper", T::reals)
          .unit("m")
          .length(-1)
          .optional("required without [[target.body]]")
          .doc("Upper corner of the target box; its top face y = upper[1] is the impacted surface. Each extent "
               "upper - lower must be a whole number of `resolution`."));
  add(Key("target.resolution", T::real)
          .unit("m")
          .required()
          .gt(0)
          .doc("Particle spacing dx: particles sit at the centres of a square (cubic) lattice, each of mass "
               "rho0 dx^D."));
  add(Key("target.clamped", T::strings)
          .def("[]")
          .one_of({"bottom", "top", "left", "right", "front", "back"})
          .doc("Faces whose outer particle layers are held fixed: bottom (y min), top (y max), left (x min), right "
               "(x max), and in 3D back (z min) and front (z max). Empty: a free target. Box form only."));
  add(Key("target.clamp_layers", T::integer)
          .computed("ceil(2 h/dx): 3 at h/dx = 1.3")
          .ge(1)
          .le(1000)
          .doc("Particle layers held fixed at each clamped face; at least ceil(2 h/dx), so that the clamp fills "
               "a whole kernel support. Box form only."));
  add(Key("target.initial_temperature", T::real)
          .unit("K")
          .computed("the material's room_temperature")
          .gt(0)
          .doc("Initial temperature of the target."));
  add(Key("target.body", T::tables)
          .optional("none: the box form (lower, upper)")
          .doc("Instead of the box: one `[[target.body]]` table per body of simple shape, all of the target's "
               "material and filled on one lattice, the sites (k + 1/2) dx from the origin lying inside the "
               "shape (faces on multiples of dx fill a box exactly); bodies must share no site and are free (no "
               "clamped faces). Particle ids run body by body, in the order given."));
  add(Key("target.body[].shape", T::string)
          .required()
          .one_of({"box", "disc", "ring", "cylinder"})
          .doc("box (lower, upper); 2D: disc (centre, radius), ring (centre, radius, inner_radius); 3D: "
               "cylinder (base, axis, radius, length)."));
  add(Key("target.body[].lower", T::reals)
          .unit("m")
          .length(-1)
          .optional("required with shape = \"box\"")
          .doc("Lower corner of a box."));
  add(Key("target.body[].upper", T::reals)
          .unit("m")
          .length(-1)
          .optional("required with shape = \"box\"")
          .doc("Upper corner of a box, above lower in every component."));
  add(Key("target.body[].centre", T::reals)
          .unit("m")
          .length(2)
          .only_in(2)
          .optional("required with disc and ring")
          .doc("Centre of a disc or ring."));
  add(Key("target.body[].radius", T::real)
          .unit("m")
          .optional("required with disc, ring and cylinder")
          .gt(0)
          .doc("Radius of a disc or cylinder; outer radius of a ring."));
  add(Key("target.body[].inner_radius", T::real)
          .unit("m")
          .optional("required with ring")
          .gt(0)
          .only_in(2)
          .doc("Inner radius of a ring, below radius."));
  add(Key("target.body[].base", T::reals)
          .unit("m")
          .length(3)
          .only_in(3)
          .optional("required with cylinder")
          .doc("Centre of a cylinder's base disc."));
  add(Key("target.body[].axis", T::string)
          .optional("required with cylinder")
          .one_of({"x", "y", "z"})
          .only_in(3)
          .doc("Direction of a cylinder from its base."));
  add(Key("target.body[].length", T::real)
          .unit("m")
          .optional("required with cylinder")
          .gt(0)
          .only_in(3)
          .doc("Length of a cylinder along its axis."));
  add(Key("target.body[].velocity", T::reals)
          .unit("m/s")
          .length(-1)
          .optional("zero: at rest")
          .ge(-kMaxSpeed)
          .le(kMaxSpeed)
          .doc("Initial velocity of every particle of the body."));

  // ---- material tables ----
  add(Key("material.base", T::string)
          .optional("none")
          .doc("Only in a scene's `[target.material]`: a material of the materials file to start from; the other "
               "keys of the table override its values. Without it the table must define every key it needs."));
  add(Key("material.name", T::string)
          .computed("the entry's key; inline: base + \" (modified)\"")
          .doc("Display name."));
  add(Key("material.density", T::real).unit("kg/m^3").required().gt(0).doc("Reference density rho0."));
  add(Key("material.youngs_modulus", T::real).unit("Pa").required().gt(0).doc("Young's modulus E."));
  add(Key("material.poisson_ratio", T::real).unit("-").required().gt(-1).lt(0.5).doc("Poisson's ratio nu."));
  add(Key("material.eos", T::string)
          .def("\"mie_grueneisen\"")
          .one_of({"mie_grueneisen", "linear"})
          .doc("Equation of state: Mie-Grueneisen (Liu & Liu form) or linear p = K (rho/rho0 - 1)."));
  add(Key("material.bulk_modulus", T::real)
          .unit("Pa")
          .computed("E / (3 (1 - 2 nu))")
          .gt(0)
          .doc("K of the linear EOS; used only with eos = \"linear\"."));
  add(Key("material.mie_grueneisen", T::table)
          .optional("required with eos = \"mie_grueneisen\"")
          .doc("The Mie-Grueneisen parameters."));
  add(Key("material.mie_grueneisen.bulk_sound_speed", T::real)
          .unit("m/s")
          .required()
          .gt(0)
          .doc("C0, intercept of the Us-up Hugoniot."));
  add(Key("material.mie_grueneisen.hugoniot_slope", T::real).unit("-").required().ge(0).doc("S, slope of Us-up."));
  add(Key("material.mie_grueneisen.gruneisen_gamma", T::real).unit("-").required().ge(0).doc("Gamma0."));
  add(Key("material.room_temperature", T::real)
          .unit("K")
          .def("293.0")
          .gt(0)
          .doc("Tr of the Johnson-Cook flow and damage models (one value for both)."));
  add(Key("material.melt_temperature", T::real)
          .unit("K")
          .required()
          .gt(0)
          .with({"thermal_softening", "damage"})
          .doc("Tm of the Johnson-Cook flow and damage models; must exceed room_temperature."));
  add(Key("material.specific_heat", T::real)
          .unit("J/(kg K)")
          .required()
          .gt(0)
          .with({"thermal_softening"})
          .doc("cp, for adiabatic heating."));
  add(Key("material.taylor_quinney", T::real)
          .unit("-")
          .def("0.9")
          .ge(0)
          .le(1)
          .with({"thermal_softening"})
          .doc("chi: fraction of plastic work turned into heat."));
  add(Key("material.flow", T::table).optional("required with plasticity").doc("Johnson-Cook flow stress."));
  add(Key("material.flow.A", T::real).unit("Pa").required().ge(0).with({"plasticity"}).doc("Initial yield stress."));
  add(Key("material.flow.B", T::real).unit("Pa").required().ge(0).with({"plasticity"}).doc("Hardening modulus."));
  add(Key("material.flow.n", T::real).unit("-").required().gt(0).with({"plasticity"}).doc("Hardening exponent."));
  add(Key("material.flow.C", T::real)
          .unit("-")
          .optional("required with rate_law = \"johnson_cook\"")
          .ge(0)
          .with({"plasticity"})
          .doc("Johnson-Cook strain-rate coefficient (rate_law = \"johnson_cook\")."));
  add(Key("material.flow.m", T::real)
          .unit("-")
          .required()
          .gt(0)
          .with({"thermal_softening"})
          .doc("Thermal-softening exponent."));
  add(Key("material.flow.reference_strain_rate", T::real)
          .unit("1/s")
          .def("1.0")
          .gt(0)
          .with({"plasticity"})
          .doc("epsdot0 of the Johnson-Cook rate term."));
  add(Key("material.flow.strain_hardening", T::boolean)
          .def("true")
          .with({"plasticity"})
          .doc("false: perfectly plastic, sigma_y = A x rate and thermal factors."));
  add(Key("material.flow.rate_law", T::string)
          .def("\"johnson_cook\"")
          .one_of({"johnson_cook", "cowper_symonds", "none"})
          .with({"plasticity"})
          .doc("Strain-rate factor: 1 + C ln(epsdot/epsdot0), 1 + (epsdot/D)^(1/q), or 1."));
  add(Key("material.flow.rate_measure", T::string)
          .def("\"total\"")
          .one_of({"plastic", "total"})
          .with({"plasticity"})
          .doc("The strain rate the rate factor (and the damage criterion's D4) reads: the plastic "
               "strain rate of the step, as Johnson & Cook define it, or the total equivalent strain rate."));
  add(Key("material.flow.cowper_symonds_D", T::real)
          .unit("1/s")
          .optional("required with rate_law = \"cowper_symonds\"")
          .gt(0)
          .with({"plasticity"})
          .doc("D of the Cowper-Symonds rate law."));
  add(Key("material.flow.cowper_symonds_q", T::real)
          .unit("-")
          .optional("required with rate_law = \"cowper_symonds\"")
          .gt(0)
          .with({"plasticity"})
          .doc("q of the Cowper-Symonds rate law."));
  add(Key("material.damage", T::table).optional("required with damage").doc("Johnson-Cook (1985) damage."));
  for (const char* d : {"D1", "D2", "D3", "D4", "D5"})
    add(Key(std::string("material.damage.") + d, T::real)
            .unit("-")
            .required()
            .with({"damage"})
            .doc(std::string("Failure-strain constant ") + d + "."));
  add(Key("material.damage.evolution", T::string)
          .def("\"fracture_energy\"")
          .one_of({"fracture_energy", "instant"})
          .with({"damage"})
          .doc("What follows the Johnson-Cook criterion. \"fracture_energy\": the particle softens, yield stress and "
               "tension times (1 - D), dD = sigma_y depsp dx / (2 G_f), so a crack takes G_f per unit area at every "
               "particle size (Hillerborg; crack band). \"instant\": fails at the criterion with full strength "
               "(unregularised: fracture depends on the particle size)."));
  add(Key("material.damage.fracture_energy", T::real)
          .unit("J/m^2")
          .optional("required with evolution = \"fracture_energy\"")
          .gt(0)
          .with({"damage"})
          .doc("G_f, the energy a crack takes per unit area (plane-strain toughness K_Ic^2 (1 - nu^2) / E)."));
  add(Key("material.damage.nonlocal_radius", T::real)
          .unit("m")
          .def("0.0")
          .ge(0)
          .with({"damage"})
          .doc("R: with evolution = \"fracture_energy\", the criterion's increments are averaged over this radius "
               "(bell weight, Bazant & Jirasek) so that cracks start where the material's neighbourhood, not one "
               "particle, has met it; converges for dx of R/3 or less. 0: the local criterion."));
  add(Key("material.damage.reference_strain_rate", T::real)
          .unit("1/s")
          .def("1.0")
          .gt(0)
          .with({"damage"})
          .doc("epsdot0 of the damage rate term."));
  add(Key("material.damage.minimum_failure_strain", T::real)
          .unit("-")
          .def("0.01")
          .gt(0)
          .with({"damage"})
          .doc("Floor on the failure strain (the Al6061-T6 fit goes negative at high triaxiality)."));
  add(Key("material.damage.triaxiality_cutoff", T::real)
          .unit("-")
          .def(detail::number_text(-1.0 / 3.0))
          .minus_infinity()
          .with({"damage"})
          .doc("No damage at stress triaxiality <= this (Bao & Wierzbicki: -1/3); -inf switches the cutoff off."));
  add(Key("material.damage.maximum_triaxiality", T::real)
          .unit("-")
          .computed("the fit at every triaxiality (+inf)")
          .with({"damage"})
          .doc("Upper end of the triaxiality range the D1..D3 fit was made on; beyond it eps_f continues as "
               "Rice & Tracey's void growth, eps_f(max) exp(-1.5 (sigma* - max)). Must exceed "
               "triaxiality_cutoff, with D1 + D2 exp(D3 max) > 0."));
}

}  // namespace grit::scene::schema_keys
