#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <ifem/base/input_error.h>
#include <ifem/app/application.h>
#include <ifem/app/fluid_scene.h>
#include <ifem/app/ifem_scene.h>
#include <ifem/app/run_options.h>
#include <ifem/app/scene_input.h>
#include <ifem/app/solid_scene.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace ifem
{
  namespace app
  {
    namespace
    {
      const char *usage =
        "Usage: ifem [options] scene.prm\n"
        "\n"
        "Runs the scene the parameter file describes (see prm/ for examples).\n"
        "\n"
        "Options:\n"
        "  -h, --help              this text\n"
        "  -p, --print-parameters  print every parameter with its default and documentation\n"
        "  -s, --set S/E=value     override entry E of subsection S (nested: A/B/E=value),\n"
        "                          after the file is read; may be repeated\n"
        "      --no-timing         no timing table and no wall-clock figures (for tests)\n";

      /** "A/B/entry=value" as parameter-file text. */
      std::string
      override_as_prm(const std::string &assignment)
      {
        const auto eq = assignment.find('=');
        IFEM_CHECK_INPUT(eq != std::string::npos,
                         "--set '" + assignment + "': expected Subsection/Entry=value");
        const std::string path  = assignment.substr(0, eq);
        const std::string value = assignment.substr(eq + 1);
        auto              parts = Utilities::split_string_list(path, '/');
        IFEM_CHECK_INPUT(!parts.empty() && !parts.back().empty(),
                         "--set '" + assignment + "': no entry name");
        std::ostringstream text;
        for (unsigned int i = 0; i + 1 < parts.size(); ++i)
          text << "subsection " << parts[i] << "\n";
        text << "set " << parts.back() << " = " << value << "\n";
        for (unsigned int i = 0; i + 1 < parts.size(); ++i)
          text << "end\n";
        return text.str();
      }

      /**
       * Reads @p file into @p prm. An 'include other.prm' line (outside any subsection) reads
       * that file at that point, its path taken relative to the including file (deal.II's
       * own include opens it relative to the working directory), so that a scene can build
       * on a base scene wherever ifem is started, and includes may nest. Messages keep the
       * line numbers of each file.
       */
      void
      parse_scene_file(ParameterHandler &prm, const std::string &file, const unsigned int depth)
      {
        IFEM_CHECK_INPUT(depth < 16, file + ": includes nested too deeply (a cycle?)");
        std::ifstream in(file);
        IFEM_CHECK_INPUT(in.good(), "cannot open the scene file '" + file + "'");
        const std::filesystem::path base = std::filesystem::path(file).parent_path();
        std::string                 segment, line;
        unsigned int                line_number = 0, subsection_depth = 0;
        auto                        flush = [&]() {
          std::istringstream text(segment);
          prm.parse_input(text, file);
        };
        while (std::getline(in, line))
          {
            ++line_number;
            std::istringstream words(line.substr(0, line.find('#')));
            std::string        first;
            words >> first;
            if (first == "subsection")
              ++subsection_depth;
            else if (first == "end" && subsection_depth > 0)
              --subsection_depth;
            if (first != "include")
              {
                segment += line + "\n";
                continue;
              }
            IFEM_CHECK_INPUT(subsection_depth == 0,
                             file + ": line " + std::to_string(line_number) +
                               ": 'include' is only supported outside subsections");
            std::string path;
            std::getline(words >> std::ws, path);
            path.erase(path.find_last_not_of(" \t\r") + 1);
            std::filesystem::path p(path);
            if (p.is_relative())
              p = base / p;
            IFEM_CHECK_INPUT(std::filesystem::exists(p),
                             file + ": line " + std::to_string(line_number) +
                               ": cannot open the included file '" + p.string() + "'");
            flush();
            parse_scene_file(prm, p.string(), depth + 1);
            segment = std::string(line_number, '\n'); // the next line keeps its number
          }
        flush();
      }
    } // namespace



    namespace
    {
      /** What the command line asks for. */
      struct CommandLine
      {
        enum class Action
        {
          run,
          help,
          print_parameters,
          error ///< the message is printed; exit status 1
        };
        Action                   action = Action::run;
        RunOptions               options;
        std::string              scene_file;
        std::vector<std::string> overrides; ///< --set S/E=value
      };

      /** Reads the options; prints the messages of a bad command line on rank 0. */
      CommandLine
      parse_command_line(int argc, char **argv, const bool is_root)
      {
        CommandLine command;
        auto        fail = [&](const std::string &message) {
          if (is_root)
            std::cerr << message;
          command.action = CommandLine::Action::error;
          return command;
        };
        for (int i = 1; i < argc; ++i)
          {
            const std::string arg = argv[i];
            if (arg == "-h" || arg == "--help")
              {
                command.action = CommandLine::Action::help;
                return command;
              }
            else if (arg == "-p" || arg == "--print-parameters")
              {
                command.action = CommandLine::Action::print_parameters;
                return command;
              }
            else if (arg == "-s" || arg == "--set")
              {
                if (i + 1 >= argc)
                  return fail("ifem: " + arg + " needs Subsection/Entry=value\n");
                command.overrides.emplace_back(argv[++i]);
              }
            else if (arg == "--no-timing")
              command.options.print_timing = false;
            else if (!arg.empty() && arg[0] == '-')
              return fail("ifem: unknown option '" + arg + "'\n" + usage);
            else if (command.scene_file.empty())
              command.scene_file = arg;
            else
              return fail("ifem: only one scene file, got '" + command.scene_file + "' and '" +
                          arg + "'\n");
          }
        if (command.scene_file.empty())
          return fail(usage);
        return command;
      }

      /**
       * Writes every parameter of the run to <output directory>/parameters_used.prm (rank 0;
       * an InputError naming Output/Directory on every rank if that fails).
       */
      void
      write_parameters_used(ParameterHandler      &prm,
                            const SceneParameters &scene,
                            const std::string     &scene_file,
                            const bool             is_root)
      {
        std::string output_error;
        if (is_root)
          {
            try
              {
                std::filesystem::create_directories(scene.output_directory);
                std::ofstream used(scene.output_directory + "/parameters_used.prm");
                if (!used.good())
                  throw std::runtime_error("cannot write parameters_used.prm");
                used << "# Parameters of the run of " << scene_file << " (all entries)\n";
                prm.print_parameters(used, ParameterHandler::ShortPRM);
              }
            catch (const std::exception &e)
              {
                output_error = "Output/Directory: cannot write into '" +
                               scene.output_directory + "': " + e.what();
              }
          }
        output_error = Utilities::MPI::broadcast(MPI_COMM_WORLD, output_error, 0);
        IFEM_CHECK_INPUT(output_error.empty(), output_error);
      }

      /** Builds the scene of Scene/Kind and Scene/Dimension and runs it. */
      void
      run_scene(const SceneInput &input, const RunOptions &options)
      {
        const SceneParameters &scene = input.scene;
        if (scene.kind == "ifem")
          {
            if (scene.dimension == 2)
              IFEMScene<2>(input, options).run();
            else
              IFEMScene<3>(input, options).run();
          }
        else if (scene.kind == "solid")
          {
            if (scene.dimension == 2)
              SolidScene<2>(input, options).run();
            else
              SolidScene<3>(input, options).run();
          }
        else if (scene.dimension == 2)
          FluidScene<2>(input, options).run();
        else
          FluidScene<3>(input, options).run();
      }
    } // namespace



    int
    run_application(int argc, char **argv)
    {
      const bool       is_root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
      SceneInput       input;
      ParameterHandler prm;
      input.add_parameters(prm);

      const CommandLine command = parse_command_line(argc, argv, is_root);
      switch (command.action)
        {
          case CommandLine::Action::help:
            if (is_root)
              std::cout << usage;
            return 0;
          case CommandLine::Action::print_parameters:
            if (is_root)
              prm.print_parameters(std::cout, ParameterHandler::PRM);
            return 0;
          case CommandLine::Action::error:
            return 1;
          case CommandLine::Action::run:
            break;
        }
      const std::string &scene_file = command.scene_file;

      try
        {
          {
            std::ifstream in(scene_file);
            IFEM_CHECK_INPUT(in.good(), "cannot open the scene file '" + scene_file + "'");
          }
          try
            {
              parse_scene_file(prm, scene_file, 0);
              for (const auto &o : command.overrides)
                prm.parse_input_from_string(override_as_prm(o), "--set " + o);
            }
          catch (const ExceptionBase &e)
            {
              throw InputError(one_line_message(e));
            }

          input.scene.check();
          // the parameters used, next to the output
          write_parameters_used(prm, input.scene, scene_file, is_root);
          input.check_modules();
          run_scene(input, command.options);
        }
      catch (const InputError &e)
        {
          std::cout << std::flush; // the report so far first: stderr is not buffered
          if (is_root)
            std::cerr << "ifem: error in " << (scene_file.empty() ? "input" : scene_file)
                      << ": " << e.what() << std::endl;
          return 1;
        }
      catch (const RunAborted &e)
        {
          std::cout << std::flush;
          if (is_root)
            std::cerr << "ifem: run stopped: " << e.what() << std::endl;
          return 2;
        }
      return 0;
    }
  } // namespace app
} // namespace ifem
