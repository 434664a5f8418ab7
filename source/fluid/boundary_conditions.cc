#include <deal.II/base/utilities.h>

#include <ifem/base/expression_list.h>
#include <ifem/base/input_error.h>
#include <ifem/fluid/boundary_conditions.h>

#include <cctype>
#include <sstream>

namespace ifem
{
  namespace fluid
  {
    namespace
    {
      /** True if the variable t occurs in @p expression as a name of its own. */
      bool
      names_time(const std::string &expression)
      {
        const auto is_name_char = [](const char c) {
          return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
        };
        for (std::size_t i = 0; i < expression.size(); ++i)
          if (expression[i] == 't' && (i == 0 || !is_name_char(expression[i - 1])) &&
              (i + 1 == expression.size() || !is_name_char(expression[i + 1])))
            return true;
        return false;
      }



      std::vector<types::boundary_id>
      parse_ids(const std::string &text, const std::string &entry)
      {
        std::vector<types::boundary_id> ids;
        for (const auto &item : Utilities::split_string_list(text, ','))
          {
            int id = -1;
            try
              {
                std::size_t used = 0;
                id               = std::stoi(item, &used);
                if (used != item.size())
                  id = -1;
              }
            catch (...)
              {
              }
            IFEM_CHECK_INPUT(id >= 0 && id < 255,
                             entry + ": '" + item + "' is not a boundary id (0-254)");
            ids.push_back(static_cast<types::boundary_id>(id));
          }
        IFEM_CHECK_INPUT(!ids.empty(), entry + ": a condition names no boundary id");
        return ids;
      }



      template <int dim>
      ComponentMask
      parse_components(const std::string &text, const std::string &entry)
      {
        std::vector<bool> selected(dim + 1, false);
        const char       *names[3] = {"u", "v", "w"};
        for (const auto &item : Utilities::split_string_list(text, ','))
          {
            bool known = false;
            if (item == "velocity")
              {
                for (unsigned int d = 0; d < dim; ++d)
                  selected[d] = true;
                known = true;
              }
            for (unsigned int d = 0; d < dim; ++d)
              if (item == names[d])
                {
                  selected[d] = true;
                  known       = true;
                }
            IFEM_CHECK_INPUT(known,
                             entry + ": unknown velocity component '" + item + "' (use u, v" +
                               (dim == 3 ? ", w" : "") + " or velocity)");
          }
        return ComponentMask(selected);
      }
    } // namespace



    void
    BoundaryConditionParameters::add_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Fluid boundary conditions");
      {
        prm.add_parameter(
          "Dirichlet",
          dirichlet,
          "Prescribed velocity: 'ids : components : expressions', several separated by "
          "'|'. Components: u, v, w or velocity; one expression of x, y, z, t per "
          "component, separated by ';'. Example: "
          "'0 : velocity : 4*U*y*(H-y)/H^2; 0 | 2, 3 : velocity : 0; 0'.");
        prm.add_parameter("Traction",
                          traction,
                          "Prescribed traction: 'ids : expressions' (dim expressions, ';'), "
                          "several separated by '|'. Boundaries named nowhere are "
                          "do-nothing (zero traction).");
        prm.add_parameter("Constants",
                          constants,
                          "Constants usable in the expressions: 'U = 0.3, H = 0.41'.");
      }
      prm.leave_subsection();
    }



    template <int dim>
    BoundaryConditions<dim>::BoundaryConditions(const BoundaryConditionParameters &parameters)
    {
      using namespace expression_list;
      const std::string dirichlet_entry = "Fluid boundary conditions/Dirichlet";
      const std::string traction_entry  = "Fluid boundary conditions/Traction";
      function_constants =
        parse_constants(parameters.constants, "Fluid boundary conditions/Constants");
      const std::string &dirichlet_string = parameters.dirichlet;
      const std::string &traction_string  = parameters.traction;

      std::set<types::boundary_id> seen;
      for (const auto &condition : split_conditions(dirichlet_string))
        {
          const auto fields = split_fields(condition, 3);
          IFEM_CHECK_INPUT(fields.size() == 3,
                           dirichlet_entry +
                             ": expected 'ids : components : "
                             "expressions' in '" +
                             condition + "'");
          Dirichlet d;
          d.ids  = parse_ids(fields[0], dirichlet_entry);
          d.mask = parse_components<dim>(fields[1], dirichlet_entry);
          // one expression per masked component; the function has dim+1 components
          const auto expressions = Utilities::split_string_list(fields[2], ';');
          IFEM_CHECK_INPUT(expressions.size() == d.mask.n_selected_components(),
                           dirichlet_entry + ": " +
                             std::to_string(d.mask.n_selected_components()) +
                             " component(s) named but " + std::to_string(expressions.size()) +
                             " expression(s) given in '" + condition + "'");
          std::string  full;
          unsigned int next = 0;
          for (unsigned int c = 0; c < dim + 1; ++c)
            full += (c ? ";" : "") + (d.mask[c] ? expressions[next++] : std::string("0"));
          d.function =
            make_parsed_function<dim>(full, dim + 1, function_constants, dirichlet_entry);
          d.time_dependent = names_time(fields[2]);
          for (const auto id : d.ids)
            {
              IFEM_CHECK_INPUT(seen.insert(id).second,
                               dirichlet_entry + ": boundary id " + std::to_string(id) +
                                 " is named twice");
            }
          dirichlet_conditions.push_back(std::move(d));
        }

      for (const auto &condition : split_conditions(traction_string))
        {
          const auto fields = split_fields(condition, 2);
          IFEM_CHECK_INPUT(fields.size() == 2,
                           traction_entry + ": expected 'ids : expressions' in '" + condition +
                             "'");
          Traction tr;
          tr.ids = parse_ids(fields[0], traction_entry);
          tr.function =
            make_parsed_function<dim>(fields[1], dim, function_constants, traction_entry);
          for (const auto id : tr.ids)
            IFEM_CHECK_INPUT(seen.insert(id).second,
                             traction_entry + ": boundary id " + std::to_string(id) +
                               " has a Dirichlet or another traction condition already");
          traction_conditions.push_back(std::move(tr));
        }
    }



    template <int dim>
    void
    BoundaryConditions<dim>::check_boundary_ids(
      const std::set<types::boundary_id> &mesh_ids) const
    {
      std::ostringstream available;
      for (const auto id : mesh_ids)
        available << (available.tellp() > 0 ? ", " : "") << id;
      auto check = [&](const types::boundary_id id, const std::string &entry) {
        IFEM_CHECK_INPUT(mesh_ids.count(id) == 1,
                         "Fluid boundary conditions/" + entry + ": boundary id " +
                           std::to_string(id) +
                           " is not on the fluid mesh (its ids: " + available.str() + ")");
      };
      for (const auto &d : dirichlet_conditions)
        for (const auto id : d.ids)
          check(id, "Dirichlet");
      for (const auto &t : traction_conditions)
        for (const auto id : t.ids)
          check(id, "Traction");
    }



    template <int dim>
    void
    BoundaryConditions<dim>::set_time(const double t)
    {
      for (auto &d : dirichlet_conditions)
        d.function->set_time(t);
      for (auto &tr : traction_conditions)
        tr.function->set_time(t);
    }



    template <int dim>
    const FunctionParser<dim> *
    BoundaryConditions<dim>::traction_on(const types::boundary_id id) const
    {
      for (const auto &tr : traction_conditions)
        for (const auto i : tr.ids)
          if (i == id)
            return tr.function.get();
      return nullptr;
    }



    template <int dim>
    bool
    BoundaryConditions<dim>::dirichlet_is_time_dependent() const
    {
      for (const auto &d : dirichlet_conditions)
        if (d.time_dependent)
          return true;
      return false;
    }



    template <int dim>
    bool
    BoundaryConditions<dim>::velocity_prescribed_everywhere(
      const std::set<types::boundary_id> &mesh_ids) const
    {
      for (const auto id : mesh_ids)
        {
          bool full = false;
          for (const auto &d : dirichlet_conditions)
            for (const auto i : d.ids)
              if (i == id && d.mask.n_selected_components() == dim)
                full = true;
          if (!full)
            return false;
        }
      return true;
    }



    template <int dim>
    std::string
    BoundaryConditions<dim>::describe(const std::set<types::boundary_id> &mesh_ids) const
    {
      std::ostringstream out;
      const char        *names[3] = {"u", "v", "w"};
      for (const auto id : mesh_ids)
        {
          out << "  boundary " << id << ": ";
          std::string what = "do-nothing";
          for (const auto &d : dirichlet_conditions)
            for (const auto i : d.ids)
              if (i == id)
                {
                  what = "Dirichlet on";
                  for (unsigned int c = 0; c < dim; ++c)
                    if (d.mask[c])
                      what += std::string(" ") + names[c];
                }
          for (const auto &t : traction_conditions)
            for (const auto i : t.ids)
              if (i == id)
                what = "traction";
          out << what << "\n";
        }
      return out.str();
    }



    template class BoundaryConditions<2>;
    template class BoundaryConditions<3>;
  } // namespace fluid
} // namespace ifem
